"""The launch files (src/exoter_bringup/launch/*.launch.py) start what `exoter run` starts.

ROS 2's `launch` and `launch_ros` are not installable here, so the files are read with ``ast``
(never imported) and checked against the scenario runner's registry: each ``Node(...)`` is a
registry node (or the recorder) with its package, executable and node name, reads its own
package's parameter file (share/<package>/config/<package>.yaml), and gets the runner's
defaults (NodeSpec.defaults) as overrides; the sim gets no use_sim_time (it is the clock),
every other registry node use_sim_time from the argument; every node takes the namespace
argument and remaps /clock into it; every LaunchConfiguration used is declared. A file that
includes another (``IncludeLaunchDescription``, traverse.launch.py includes sim.launch.py)
starts the included file's nodes too, and passes it every argument it declares, as its own
argument of the same name.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
import yaml

from exoter_bringup.orchestration.registry import (
    MODE_SELECTOR_NODE,
    NODES,
    PLANNER_NODE,
    RECORDER,
    SIM_NODE,
    NodeSpec,
    known_parameters,
    node_keys,
)

REPO_ROOT = Path(__file__).resolve().parents[1]
LAUNCH_DIR = REPO_ROOT / "src" / "exoter_bringup" / "launch"
INSTALL = REPO_ROOT / "ros_ws" / "install"
SPECS: dict[tuple[str, str], NodeSpec] = {
    (s.package, s.executable): s for s in [*NODES.values(), RECORDER]}
# what each launch file starts: sim.launch.py the runner's sim + planner (`exoter sim --ros`,
# the smallest scenario), traverse.launch.py every registry node and the recorder
EXPECTED = {
    "sim.launch.py": {SIM_NODE, PLANNER_NODE},
    "traverse.launch.py": set(NODES) | {RECORDER.name},
}
REQUIRED_ARGUMENTS = {
    "sim.launch.py": {"course", "sensor_profile", "drive_model", "namespace", "use_sim_time",
                      "share_process"},
    "traverse.launch.py": {"course", "sensor_profile", "drive_model", "namespace",
                           "use_sim_time", "record", "bag_dir", "share_process"},
}


def call_name(node: ast.AST) -> str | None:
    if isinstance(node, ast.Call):
        func = node.func
        if isinstance(func, ast.Name):
            return func.id
        if isinstance(func, ast.Attribute):
            return func.attr
    return None


CONTAINER = ("exoter_bringup", "exoter_node_container")
SHARE = "share_process"  # the argument that puts the sim and the planner in one process


@dataclass
class LaunchNode:
    """A node a launch file starts: a ``Node(...)``, or one of the nodes an
    exoter_node_container ``Node(...)`` hosts (``container``: that Node's keywords; ``kwargs``
    then gives the hosted node's package, executable and name from the registry)."""

    line: int
    kwargs: dict[str, ast.expr]
    container: dict[str, ast.expr] | None = None

    def text(self, key: str) -> str | None:
        value = self.kwargs.get(key)
        return value.value if isinstance(value, ast.Constant) else None

    def shared(self) -> bool | None:
        """True: started when share_process is true, False: when it is false, None: either."""
        condition = self.kwargs.get("condition")
        if call_name(condition) in ("IfCondition", "UnlessCondition"):
            assert isinstance(condition, ast.Call)
            if configuration_of(condition.args[0]) == SHARE:
                return call_name(condition) == "IfCondition"
        return None


@dataclass
class LaunchFile:
    """What one launch file declares and starts, read with ast."""

    path: Path
    tree: ast.Module
    names: dict[str, ast.expr] = field(default_factory=dict)  # simple `x = ...` assignments
    arguments: dict[str, Any] = field(default_factory=dict)  # declared name -> default
    nodes: list[LaunchNode] = field(default_factory=list)
    # included launch files: (package, file name) -> launch_arguments (name -> expression)
    includes: dict[tuple[str, str], dict[str, ast.expr]] = field(default_factory=dict)

    @classmethod
    def read(cls, path: Path) -> LaunchFile:
        lf = cls(path, ast.parse(path.read_text(), filename=str(path)))
        for node in ast.walk(lf.tree):
            if (isinstance(node, ast.Assign) and len(node.targets) == 1
                    and isinstance(node.targets[0], ast.Name)):
                assert node.targets[0].id not in lf.names, f"{path}: {node.targets[0].id} " \
                    "assigned twice (the test resolves simple names only)"
                lf.names[node.targets[0].id] = node.value
        for node in ast.walk(lf.tree):
            name = call_name(node)
            if name == "DeclareLaunchArgument":
                assert isinstance(node, ast.Call)
                arg = node.args[0] if node.args else _kw(node, "name")
                assert isinstance(arg, ast.Constant), f"{path}:{node.lineno}: argument name"
                default = _kw(node, "default_value")
                lf.arguments[arg.value] = (default.value if isinstance(default, ast.Constant)
                                           else None)
            elif name == "Node":
                assert isinstance(node, ast.Call)
                kwargs = {k.arg: lf.resolve(k.value) for k in node.keywords if k.arg}
                launched = LaunchNode(node.lineno, kwargs)
                if (launched.text("package"), launched.text("executable")) != CONTAINER:
                    lf.nodes.append(launched)
                    continue
                hosted = kwargs.get("arguments")
                assert isinstance(hosted, ast.List) and all(
                    isinstance(e, ast.Constant) for e in hosted.elts), \
                    f"{path.name}:{node.lineno}: the container's nodes, arguments=[names]"
                for e in hosted.elts:
                    spec = {s.name: s for s in SPECS.values()}[e.value]  # type: ignore[attr-defined]
                    own = {"package": spec.package, "executable": spec.executable,
                           "name": spec.name}
                    lf.nodes.append(LaunchNode(node.lineno, {
                        **kwargs, **{k: ast.Constant(v) for k, v in own.items()}}, kwargs))
            elif name == "IncludeLaunchDescription":
                assert isinstance(node, ast.Call)
                lf.includes[_included_file(path, node)] = _launch_arguments(path, node)
        return lf

    def started(self, share: bool) -> list[LaunchNode]:
        """Its nodes and those of the files it includes (one level: the project's), with
        share_process ``share``."""
        out = list(self.nodes)
        for package, name in self.includes:
            assert package == "exoter_bringup", f"{self.path.name}: includes {package}"
            out += LaunchFile.read(LAUNCH_DIR / name).nodes
        return [n for n in out if n.shared() in (None, share)]

    def resolve(self, expr: ast.expr) -> ast.expr:
        """``expr`` with a name bound by a simple assignment in the file replaced by its value
        (recursively into lists, tuples and dicts)."""
        if isinstance(expr, ast.Name) and expr.id in self.names:
            return self.resolve(self.names[expr.id])
        if isinstance(expr, ast.List | ast.Tuple):
            return type(expr)(elts=[self.resolve(e) for e in expr.elts], ctx=expr.ctx)
        if isinstance(expr, ast.Dict):
            keys: list[ast.expr | None] = []
            values: list[ast.expr] = []
            for key, value in zip(expr.keys, expr.values, strict=True):
                value = self.resolve(value)
                if key is None:  # {**other}: its items, in place
                    assert isinstance(value, ast.Dict), f"{self.path.name}: **{ast.dump(value)}"
                    keys += value.keys
                    values += value.values
                else:
                    keys.append(key)
                    values.append(value)
            return ast.Dict(keys=keys, values=values)
        return expr

    def used_configurations(self) -> list[tuple[int, str]]:
        out = []
        for node in ast.walk(self.tree):
            if call_name(node) == "LaunchConfiguration":
                assert isinstance(node, ast.Call)
                arg = node.args[0] if node.args else _kw(node, "variable_name")
                assert isinstance(arg, ast.Constant), f"{self.path}:{node.lineno}"
                out.append((node.lineno, arg.value))
        return out


def _included_file(path: Path, call: ast.Call) -> tuple[str, str]:
    """``IncludeLaunchDescription(PythonLaunchDescriptionSource(os.path.join(
    get_package_share_directory(P), "launch", F)), ...)`` -> (P, F)."""
    source = call.args[0] if call.args else None
    assert call_name(source) == "PythonLaunchDescriptionSource", f"{path.name}:{call.lineno}"
    assert isinstance(source, ast.Call)
    join = source.args[0]
    assert call_name(join) == "join" and isinstance(join, ast.Call), f"{path.name}:{call.lineno}"
    share, *parts = join.args
    assert call_name(share) == "get_package_share_directory" and isinstance(share, ast.Call)
    values = [share.args[0], *parts]
    assert all(isinstance(v, ast.Constant) for v in values), f"{path.name}:{call.lineno}"
    package, folder, name = (v.value for v in values)  # type: ignore[attr-defined]
    assert folder == "launch", f"{path.name}:{call.lineno}"
    return package, name


def _launch_arguments(path: Path, call: ast.Call) -> dict[str, ast.expr]:
    """``launch_arguments={...}.items()`` -> the dict."""
    given = _kw(call, "launch_arguments")
    assert (isinstance(given, ast.Call) and isinstance(given.func, ast.Attribute)
            and given.func.attr == "items" and isinstance(given.func.value, ast.Dict)), \
        f"{path.name}:{call.lineno}: launch_arguments={{...}}.items()"
    d = given.func.value
    out = {}
    for key, value in zip(d.keys, d.values, strict=True):
        assert isinstance(key, ast.Constant), f"{path.name}:{call.lineno}"
        out[key.value] = value
    return out


def _kw(call: ast.Call, name: str) -> ast.expr | None:
    return next((k.value for k in call.keywords if k.arg == name), None)


def configuration_of(expr: ast.expr) -> str | None:
    """``LaunchConfiguration('x')`` or ``ParameterValue(LaunchConfiguration('x'), ...)`` -> x."""
    if call_name(expr) == "ParameterValue":
        assert isinstance(expr, ast.Call)
        expr = expr.args[0]
    if call_name(expr) == "LaunchConfiguration":
        assert isinstance(expr, ast.Call)
        arg = expr.args[0]
        return arg.value if isinstance(arg, ast.Constant) else None
    return None


def overrides(node: LaunchNode) -> dict[str, ast.expr]:
    """The parameter dicts of the node's ``parameters=[...]``, merged (later ones win)."""
    params = node.kwargs.get("parameters")
    assert isinstance(params, ast.List), f"line {node.line}: parameters must be a list"
    out: dict[str, ast.expr] = {}
    for item in params.elts:
        if isinstance(item, ast.Dict):
            for key, value in zip(item.keys, item.values, strict=True):
                assert isinstance(key, ast.Constant), f"line {node.line}: parameter name"
                out[key.value] = value
    return out


def parameter_files(node: LaunchNode) -> list[tuple[str | None, ...]]:
    """Each non-dict entry of ``parameters`` as a path: ``os.path.join(
    get_package_share_directory(P), "a", "b")`` -> (P, "a", "b"); anything else -> (None,)."""
    params = node.kwargs.get("parameters")
    assert isinstance(params, ast.List)
    out: list[tuple[str | None, ...]] = []
    for item in params.elts:
        if isinstance(item, ast.Dict):
            continue
        if (call_name(item) == "join" and isinstance(item, ast.Call) and item.args
                and call_name(item.args[0]) == "get_package_share_directory"):
            share = item.args[0]
            assert isinstance(share, ast.Call)
            parts = [share.args[0], *item.args[1:]]
            if all(isinstance(p, ast.Constant) for p in parts):
                out.append(tuple(p.value for p in parts))  # type: ignore[attr-defined]
                continue
        out.append((None,))
    return out


def launch_files() -> list[Path]:
    return sorted(LAUNCH_DIR.glob("*.launch.py"))


@pytest.fixture(scope="module", params=sorted(EXPECTED))
def launch_file(request: pytest.FixtureRequest) -> LaunchFile:
    return LaunchFile.read(LAUNCH_DIR / request.param)


def spec_of(node: LaunchNode, lf: LaunchFile) -> NodeSpec:
    key = (node.text("package"), node.text("executable"))
    assert key in SPECS, (f"{lf.path.name}:{node.line}: Node{key} is not a registry node "
                          f"nor the recorder: {sorted(SPECS)}")
    return SPECS[key]


def test_the_launch_files_are_those_expected() -> None:
    assert [p.name for p in launch_files()] == sorted(EXPECTED)
    for path in launch_files():
        tree = ast.parse(path.read_text())
        assert any(isinstance(n, ast.FunctionDef) and n.name == "generate_launch_description"
                   for n in tree.body), f"{path.name}: no generate_launch_description()"


@pytest.mark.parametrize("share", [True, False])
def test_nodes_are_registry_nodes_with_their_names(launch_file: LaunchFile, share: bool) -> None:
    started = []
    for node in launch_file.started(share):
        spec = spec_of(node, launch_file)
        assert node.text("name") == spec.name, f"{launch_file.path.name}:{node.line}"
        if node.container is not None:  # a name there would rename every node it hosts
            assert "name" not in node.container, f"{launch_file.path.name}:{node.line}"
        started.append(spec.name)
    assert len(started) == len(set(started)), f"{launch_file.path.name}: a node twice"
    assert set(started) == EXPECTED[launch_file.path.name]


def test_the_sim_and_the_planner_share_a_process_by_default_as_the_runner_starts_them(
) -> None:
    from exoter_bringup.orchestration.registry import DEFAULT_PROCESSES

    lf = LaunchFile.read(LAUNCH_DIR / "sim.launch.py")
    assert yaml.safe_load(lf.arguments[SHARE]) is True
    hosted = [spec_of(n, lf).name for n in lf.nodes if n.container is not None]
    # the runner's default group, of the nodes this file starts (the path follower, which
    # the runner adds to the group, is traverse.launch.py's and runs apart there)
    (default,) = DEFAULT_PROCESSES
    assert hosted == [n for n in default if n in EXPECTED["sim.launch.py"]]
    assert all(n.shared() is True for n in lf.nodes if n.container is not None)
    assert all(n.shared() is False for n in lf.nodes if n.container is None)
    traverse = LaunchFile.read(LAUNCH_DIR / "traverse.launch.py")
    assert traverse.arguments[SHARE] == lf.arguments[SHARE]


def test_each_node_reads_its_own_parameter_file(launch_file: LaunchFile) -> None:
    for node in launch_file.nodes:
        spec = spec_of(node, launch_file)
        files = parameter_files(node)
        where = f"{launch_file.path.name}:{node.line} ({spec.name})"
        if spec.params_file is None:
            assert files == [], f"{where}: has no parameter file in the registry"
            continue
        if node.container is not None:  # each hosted node's file (its sections), in order
            hosted = [spec_of(n, launch_file) for n in launch_file.nodes
                      if n.container is node.container]
            assert files == [(s.package, "config", s.params_file) for s in hosted], where
            continue
        assert files == [(spec.package, "config", spec.params_file)], (
            f"{where}: one parameter file, os.path.join(get_package_share_directory("
            f"{spec.package!r}), 'config', {spec.params_file!r}), then the overrides; got "
            f"{files}")
        # the file comes first: the overrides win over it
        params = node.kwargs["parameters"]
        assert isinstance(params, ast.List) and not isinstance(params.elts[0], ast.Dict)


def test_the_runner_defaults_are_the_overrides(launch_file: LaunchFile) -> None:
    for node in launch_file.nodes:
        spec = spec_of(node, launch_file)
        where = f"{launch_file.path.name}:{node.line} ({spec.name})"
        given = overrides(node)
        for name, value in spec.defaults.items():
            assert name in given, f"{where}: the runner's default {name} = {value!r} missing"
            expr = given[name]
            if isinstance(expr, ast.Constant):
                assert (type(expr.value), expr.value) == (type(value), value), where
            else:  # from a launch argument whose default is the runner's
                arg = configuration_of(expr)
                assert arg in launch_file.arguments, f"{where}: {name}: {ast.dump(expr)}"
                default = yaml.safe_load(launch_file.arguments[arg])
                assert (type(default), default) == (type(value), value), (
                    f"{where}: {name} from argument {arg} (default {default!r}), the runner "
                    f"gives {value!r}")
        if spec.name == SIM_NODE:
            # the sim is the clock; in a shared process it gets the planner's use_sim_time
            # too (a parameter dict reaches every node of the process), which it ignores
            assert node.container is not None or "use_sim_time" not in given, \
                f"{where}: the sim is the clock"
            assert configuration_of(given["course"]) == "course", where
            assert configuration_of(given["sensor_profile"]) == "sensor_profile", where
            assert configuration_of(given["drive_model"]) == "drive_model", where
        elif spec is not RECORDER:
            assert configuration_of(given["use_sim_time"]) == "use_sim_time", where


def test_every_node_takes_the_namespace_and_remaps_the_clock(launch_file: LaunchFile) -> None:
    for node in launch_file.nodes:
        where = f"{launch_file.path.name}:{node.line}"
        assert configuration_of(node.kwargs["namespace"]) == "namespace", where
        remaps = node.kwargs.get("remappings")
        assert isinstance(remaps, ast.List), where
        pairs = [tuple(e.value for e in r.elts) for r in remaps.elts
                 if isinstance(r, ast.Tuple) and all(isinstance(e, ast.Constant) for e in r.elts)]
        assert ("/clock", "clock") in pairs, f"{where}: /clock not remapped into the namespace"


def test_traverse_includes_the_sim_launch_with_its_arguments() -> None:
    """traverse.launch.py starts the sim and the planner by including sim.launch.py (one
    definition of the two), passing every argument sim.launch.py declares as its own."""
    lf = LaunchFile.read(LAUNCH_DIR / "traverse.launch.py")
    assert list(lf.includes) == [("exoter_bringup", "sim.launch.py")]
    sim = LaunchFile.read(LAUNCH_DIR / "sim.launch.py")
    given = lf.includes[("exoter_bringup", "sim.launch.py")]
    assert set(given) == set(sim.arguments)
    # each as traverse's own argument of the same name, but the planner's wait for /cmd_vel:
    # the follower's switch (it commands every tick)
    same_name = {name: name for name in given} | {"wait_for_cmd_vel": "follow_path"}
    # and the planner's wait for the mode selector's answers: always, the selector being
    # always there and in lockstep, as `exoter run` sets both
    assert isinstance(given.pop("wait_for_mode_command"), ast.Constant)
    (selector,) = [n for n in lf.nodes if spec_of(n, lf).name == MODE_SELECTOR_NODE]
    assert overrides(selector)["lockstep"].value is True
    for name, expr in given.items():
        assert configuration_of(expr) == same_name[name], name
        assert same_name[name] in lf.arguments, name
    own = {spec_of(n, lf).name for n in lf.nodes}
    assert own.isdisjoint({SIM_NODE, PLANNER_NODE})  # not repeated


def test_the_recorder_is_started_only_when_recording() -> None:
    lf = LaunchFile.read(LAUNCH_DIR / "traverse.launch.py")
    (rec,) = [n for n in lf.nodes if spec_of(n, lf) is RECORDER]
    condition = rec.kwargs.get("condition")
    assert call_name(condition) == "IfCondition"
    assert isinstance(condition, ast.Call)
    assert configuration_of(condition.args[0]) == "record"
    assert configuration_of(overrides(rec)["bag_dir"]) == "bag_dir"
    assert lf.arguments["record"] in ("true", "false")


def test_launch_configurations_are_declared(launch_file: LaunchFile) -> None:
    name = launch_file.path.name
    assert REQUIRED_ARGUMENTS[name] <= set(launch_file.arguments), name
    assert yaml.safe_load(launch_file.arguments["use_sim_time"]) is True
    assert launch_file.arguments["namespace"] == ""
    for line, arg in launch_file.used_configurations():
        assert arg in launch_file.arguments, f"{name}:{line}: LaunchConfiguration({arg!r}) " \
            "is not declared with DeclareLaunchArgument"
    # every declared argument is used
    assert set(launch_file.arguments) == {a for _, a in launch_file.used_configurations()}


def test_traverse_course_default_is_a_shipped_course() -> None:
    lf = LaunchFile.read(LAUNCH_DIR / "traverse.launch.py")
    assert (REPO_ROOT / "config" / "courses" / f"{lf.arguments['course']}.yaml").is_file()
    assert LaunchFile.read(LAUNCH_DIR / "sim.launch.py").arguments["course"] == ""


@pytest.mark.parametrize("name", sorted(REQUIRED_ARGUMENTS))
def test_sensor_profile_default_is_the_parameter_files(name: str) -> None:
    """The launch argument's default is the sim's parameter file's (the profile file's
    default profile), so a launch without it runs the sensors as `exoter run` does."""
    params = known_parameters(NODES[SIM_NODE], REPO_ROOT / "config")
    assert LaunchFile.read(LAUNCH_DIR / name).arguments["sensor_profile"] == \
        params["sensor_profile"] == ""
    assert LaunchFile.read(LAUNCH_DIR / name).arguments["drive_model"] == \
        params["drive_model"] == ""


@pytest.mark.skipif(not INSTALL.is_dir(), reason="no colcon workspace ros_ws/install: run "
                    "'make setup' to check what colcon installs")
def test_colcon_installed_the_launch_files() -> None:
    share = INSTALL / "exoter_bringup" / "share" / "exoter_bringup" / "launch"
    for path in launch_files():
        installed = share / path.name
        assert installed.is_file(), f"{installed} missing: run 'make setup'"
        assert installed.read_text() == path.read_text()


# -- the parameter files apply to a node in a namespace ---------------------------------------
@pytest.mark.graph
@pytest.mark.parametrize("spec", list(NODES.values()), ids=lambda s: s.name)
def test_parameter_file_applies_in_a_namespace(spec: NodeSpec) -> None:
    """rcl matches a parameter file's node key against the node's fully qualified name: the
    files' ``/**/<node>`` key reaches /rover1/<node> as it does /<node> (a plain ``<node>:``
    would reach the root namespace only, and launch with namespace:=rover1 would silently
    drop the file)."""
    import rclpy
    from rclpy.node import Node

    assert spec.params_file is not None
    path = REPO_ROOT / "config" / spec.params_file
    data = yaml.safe_load(path.read_text())
    assert next(iter(data)) == node_keys(spec.name)[0]
    values = data[f"/**/{spec.name}"]["ros__parameters"]
    for namespace in ("", "/rover1"):
        args = ["--ros-args", "--params-file", str(path)]
        args += ["-r", f"__ns:={namespace}"] if namespace else []
        context = rclpy.Context()
        rclpy.init(args=args, context=context)
        try:
            node = Node(spec.name, context=context,
                        automatically_declare_parameters_from_overrides=True)
            got = {name: node.get_parameter(name).value for name in values
                   if node.has_parameter(name)}
            assert node.get_fully_qualified_name() == f"{namespace}/{spec.name}"
            assert got == values, f"{path} did not reach {namespace}/{spec.name}"
            node.destroy_node()
        finally:
            rclpy.shutdown(context=context)


def test_the_follower_follows_the_sims_course_when_asked() -> None:
    lf = LaunchFile.read(LAUNCH_DIR / "traverse.launch.py")
    (follower,) = [n for n in lf.nodes if n.text("executable") == "exoter_path_follower"]
    condition = follower.kwargs.get("condition")
    assert call_name(condition) == "IfCondition"
    assert isinstance(condition, ast.Call)
    assert configuration_of(condition.args[0]) == "follow_path"
    assert configuration_of(overrides(follower)["course"]) == "course"
    assert lf.arguments["follow_path"] == "true"
