"""Runs one shard of the plot tests, so that ctest can run the shards side by
side: `shard.py INDEX COUNT` runs the units found by discovery in this folder
dealt out longest first, each to the shard with the least time so far.

A unit is one test method, or a whole class when the class has a fixture of
its own (setUpClass), so that the fixture runs once. Methods, not classes,
because one class can hold several of the longest tests (each drawing every
example's figures), and a shard of whole classes then takes twice the others.

The time of a unit is in SECONDS, by its method or its class, else one
second: a stale figure only unbalances the shards.

Run every shard in turn: for i in 0 1 2 3; do /usr/bin/python3 tests/plot/shard.py $i 4; done
"""

import os
import sys
import unittest

# Seconds the longest units take, a method's by "Class.method", else the
# class's shared evenly among its units (measured at a load of 9, so only
# their ratios count).
SECONDS = {
    "CleanFigures.test_com_and_orientation_of_every_example": 52,
    "CleanFigures.test_the_views_of_every_example_and_of_the_synthetic_plans": 41,
    "CleanFigures.test_the_figures_over_time": 32,
    "FamilyLabels.test_every_family_is_named_on_its_bar_or_in_the_table": 17.5,
    "FamilyLabels.test_no_labels_overlap": 16.6, "FamilyLabels": 24.2,
    "BodyAndOrientation.test_orientation_figure_only_with_orientation": 17.5, "BodyAndOrientation": 9,
    "SolutionFigures.test_hexapod_tripod": 12, "SolutionFigures.test_trot_with_terrain": 11.2,
    "SolutionFigures.test_terrain_file_no_animation_in_one_process": 7,
    "SolutionFigures.test_hop_with_flight_and_no_optional_keys": 6.8, "SolutionFigures": 9.2,
    "ReachBoxInTheViews": 26, "AnimationFrames": 22.5, "OptimizedDurations": 18, "ObjectiveTerms": 16.3,
    "JointsFigure": 15.7, "TimelineDefects": 12.7, "FigureSelection": 12.6, "FigureDefects": 10.8,
    "SimulateFigureInput": 10.7, "ModelComparison": 8.3, "SimulateFigure": 7.2, "MalformedInput": 6.1,
    "MpcFigures": 5.2, "SwingFeetInEveryView": 4.9,
}


def has_class_fixture(case):
    """Whether the test's class, or a base of it below TestCase, sets up a class fixture."""
    return any("setUpClass" in vars(cls) for cls in type(case).__mro__ if cls is not unittest.TestCase
               and issubclass(cls, unittest.TestCase))


def units(suite):
    """The units in order found: a class suite whole when its class has a
    fixture, else each of its tests (a failed import is one test too)."""
    for item in suite:
        if isinstance(item, unittest.TestSuite) and any(isinstance(inner, unittest.TestSuite) for inner in item):
            yield from units(item)
        elif isinstance(item, unittest.TestSuite):
            tests = list(item)
            if tests and has_class_fixture(tests[0]):
                yield item
            else:
                yield from (unittest.TestSuite([test]) for test in tests)
        else:
            yield unittest.TestSuite([item])


def seconds(unit, sizes):
    """The time a unit is expected to take: its method's, else its share of
    what its class's other methods leave, else one second."""
    case = next(iter(unit))
    name = type(case).__name__
    if unit.countTestCases() == 1 and f"{name}.{case._testMethodName}" in SECONDS:
        return SECONDS[f"{name}.{case._testMethodName}"]
    return SECONDS.get(name, 1.0) * unit.countTestCases() / sizes[name]


def dealt(found, count):
    """The units of each shard: longest first, each to the shard least loaded so far."""
    sizes = {}
    for unit in found:
        name = type(next(iter(unit))).__name__
        named = unit.countTestCases() == 1 and f"{name}.{next(iter(unit))._testMethodName}" in SECONDS
        sizes[name] = sizes.get(name, 0) + (0 if named else unit.countTestCases())
    shards = [[] for _ in range(count)]
    load = [0.0] * count
    for place in sorted(range(len(found)), key=lambda p: -seconds(found[p], sizes)):
        least = load.index(min(load))
        shards[least].append(place)
        load[least] += seconds(found[place], sizes)
    return [[found[place] for place in sorted(shard)] for shard in shards]


def main(argv):
    if len(argv) != 3 or not argv[1].isdigit() or not argv[2].isdigit() or int(argv[1]) >= int(argv[2]):
        sys.exit("usage: shard.py INDEX COUNT (0 <= INDEX < COUNT)")
    index, count = int(argv[1]), int(argv[2])
    here = os.path.dirname(os.path.abspath(__file__))
    found = list(units(unittest.defaultTestLoader.discover(here, top_level_dir=here)))
    shard = unittest.TestSuite(dealt(found, count)[index])
    if not shard.countTestCases():
        sys.exit(f"shard {index} of {count} has no tests: {len(found)} units were found")
    result = unittest.TextTestRunner(verbosity=2).run(shard)
    sys.exit(0 if result.wasSuccessful() else 1)


if __name__ == "__main__":
    main(sys.argv)
