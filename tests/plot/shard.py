"""Runs one shard of the plot tests, so that ctest can run the shards side by
side: `shard.py INDEX COUNT` runs the test classes found by discovery in
this folder whose place in the order found, counted from 0, is INDEX modulo
COUNT. A class stays whole in its shard, so its setUpClass runs once.

Run every shard in turn: for i in 0 1 2 3; do /usr/bin/python3 tests/plot/shard.py $i 4; done
"""

import os
import sys
import unittest


def class_suites(suite):
    """The suites of one test class each (or of one failed import), in order."""
    for item in suite:
        if isinstance(item, unittest.TestSuite) and any(isinstance(inner, unittest.TestSuite) for inner in item):
            yield from class_suites(item)
        elif isinstance(item, unittest.TestSuite):
            if item.countTestCases():
                yield item
        else:
            yield unittest.TestSuite([item])


def main(argv):
    if len(argv) != 3 or not argv[1].isdigit() or not argv[2].isdigit() or int(argv[1]) >= int(argv[2]):
        sys.exit("usage: shard.py INDEX COUNT (0 <= INDEX < COUNT)")
    index, count = int(argv[1]), int(argv[2])
    here = os.path.dirname(os.path.abspath(__file__))
    found = list(class_suites(unittest.defaultTestLoader.discover(here, top_level_dir=here)))
    shard = unittest.TestSuite(suite for place, suite in enumerate(found) if place % count == index)
    if not shard.countTestCases():
        sys.exit(f"shard {index} of {count} has no tests: {len(found)} classes were found")
    result = unittest.TextTestRunner(verbosity=2).run(shard)
    sys.exit(0 if result.wasSuccessful() else 1)


if __name__ == "__main__":
    main(sys.argv)
