"""The legs' reach boxes from a scenario file (`--scenario`): robot.legs'
`nominal` and `range`, for a robot not read from a URDF (solution.json then
has no `robot`). Each fault names the file, the line and the key."""

import math

from .inputs import InputError, read_input


def _fail(path, node, key, message):
    raise InputError(f"{path}:{node.start_mark.line + 1}", key, message)


def _entry(path, node, name, key):
    """The value node of `name` in the mapping node, or a fault."""
    if node.tag != "tag:yaml.org,2002:map":
        _fail(path, node, key, "expected a mapping")
    for k, v in node.value:
        if k.value == name:
            return v
    _fail(path, node, f"{key}.{name}" if key else name, "missing")


def _vector(path, node, key, least=-math.inf):
    if node.tag != "tag:yaml.org,2002:seq" or len(node.value) != 3:
        _fail(path, node, key, "expected [x, y, z]")
    values = []
    for item in node.value:
        try:
            value = float(item.value) if item.tag in ("tag:yaml.org,2002:float", "tag:yaml.org,2002:int") else None
        except ValueError:
            value = None
        if value is None or not math.isfinite(value) or value < least:
            _fail(path, item, key, f"expected 3 finite numbers{' >= 0' if least == 0 else ''}")
        values.append(value)
    return values


def load_scenario_legs(path, names):
    """[K] of {name, nominal, range} of the scenario's robot.legs, which must
    be the solution's legs `names` in order; None for a robot read from its
    URDF (its boxes are derived: solution.json has them)."""
    import yaml
    try:
        text = read_input(path).decode("utf-8")
        root = yaml.compose(text)
    except (UnicodeDecodeError, yaml.YAMLError) as e:
        line = getattr(getattr(e, "problem_mark", None), "line", None)
        raise InputError(path if line is None else f"{path}:{line + 1}", None,
                         "not a YAML scenario") from None
    if root is None:
        raise InputError(path, None, "empty file, not a scenario")
    robot = _entry(path, root, "robot", "")
    if robot.tag == "tag:yaml.org,2002:map" and any(k.value == "urdf" for k, _ in robot.value):
        return None
    legs = _entry(path, robot, "legs", "robot")
    if legs.tag != "tag:yaml.org,2002:seq" or not legs.value:
        _fail(path, legs, "robot.legs", "expected a list of legs")
    out = []
    for j, leg in enumerate(legs.value):
        key = f"robot.legs.{j}"
        out.append({"name": _entry(path, leg, "name", key).value,
                    "nominal": _vector(path, _entry(path, leg, "nominal", key), key + ".nominal"),
                    "range": _vector(path, _entry(path, leg, "range", key), key + ".range", least=0.0)})
    if [leg["name"] for leg in out] != list(names):
        _fail(path, legs, "robot.legs", f"legs {[leg['name'] for leg in out]} are not the "
                                        f"solution's {list(names)}")
    return out
