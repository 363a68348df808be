"""`exoter render`: the video of a recorded run, from a short synthetic bag written with the
project's bag writer (no DDS): the MP4's frame count and size read back with imageio-ffmpeg,
the rover in view by its chassis colour, the overlay's mode swatch, the still; the
renderer's parts on their own (marker semantics, the camera's sub-window, the ground hiding
a sunk wheel); and the user's mistakes (one line, exit code 2, nothing written)."""

from __future__ import annotations

import math
from pathlib import Path

import imageio_ffmpeg
import numpy as np
import pytest
from PIL import Image
from rclpy.serialization import serialize_message

from exoter_bag.storage import qos as qos_mod
from exoter_bag.storage.writer import BagWriter
from exoter_cli.main import main
from exoter_core.palette import CHASSIS_COLOUR, LEG_COLOUR, MODE_COLOURS, WHEEL_COLOUR, rgba

W, H = 320, 180
DURATION_S = 3.0  # the last message's log time
FIRST_MARKERS_S = 0.1
SWITCH_S = 1.5  # normal driving before, wheel walking after
SPEED_MPS = 0.05


def _stamp(msg: object, t: float) -> None:
    msg.header.stamp.sec = int(t)  # type: ignore[attr-defined]
    msg.header.stamp.nanosec = int(round((t - int(t)) * 1e9))  # type: ignore[attr-defined]


def _marker(ns: str, mid: int, mtype: int, pos: tuple[float, float, float],
            scale: tuple[float, float, float], colour: tuple[float, float, float, float],
            quat: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0), text: str = ""):
    from visualization_msgs.msg import Marker

    m = Marker(ns=ns, id=mid, type=mtype, action=Marker.ADD, text=text)
    m.header.frame_id = "odom"
    m.pose.position.x, m.pose.position.y, m.pose.position.z = pos
    (m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z,
     m.pose.orientation.w) = quat
    m.scale.x, m.scale.y, m.scale.z = scale
    m.color.r, m.color.g, m.color.b, m.color.a = colour
    return m


def rover_markers(x: float, t: float):
    """An ExoTeR-like rover at (x, 0): a chassis box, six wheels (cylinders along y), six
    legs."""
    from visualization_msgs.msg import Marker, MarkerArray

    wheel_q = (math.sin(math.pi / 4), 0.0, 0.0, math.cos(math.pi / 4))  # axis along y
    ms = [_marker("rover", 0, Marker.CUBE, (x, 0.0, 0.24), (0.5, 0.3, 0.12),
                  rgba(CHASSIS_COLOUR))]
    k = 1
    for dx in (0.25, 0.0, -0.25):
        for y in (0.31, -0.31):
            ms.append(_marker("rover", k, Marker.CYLINDER, (x + dx, y, 0.065), (0.14, 0.14, 0.1),
                              rgba(WHEEL_COLOUR), wheel_q))
            ms.append(_marker("rover", k + 1, Marker.CUBE, (x + dx, y * 0.6, 0.17),
                              (0.02, 0.2, 0.02), rgba(LEG_COLOUR)))
            k += 2
    for m in ms:
        _stamp(m, t)
    return MarkerArray(markers=ms)


def course_markers():
    from visualization_msgs.msg import Marker, MarkerArray

    ms = [_marker("terrain", 0, Marker.CUBE, (0.0, 0.0, -0.01), (2.0, 1.2, 0.02),
                  rgba("#eeeeee")),
          _marker("terrain", 1, Marker.CUBE, (2.0, 0.0, -0.01), (2.0, 1.2, 0.02),
                  rgba("#c4aa73")),
          _marker("labels", 0, Marker.TEXT_VIEW_FACING, (0.0, -0.7, 0.05), (0.0, 0.0, 0.12),
                  (0.1, 0.1, 0.1, 1.0), text="T1 0 deg")]
    return MarkerArray(markers=ms)


def path_markers(points: list[tuple[float, float, float, str]], t: float):
    from geometry_msgs.msg import Point
    from visualization_msgs.msg import Marker, MarkerArray

    clear = Marker(ns="path", action=Marker.DELETEALL)
    ms = [clear]
    stretches: list[tuple[str, list[tuple[float, float, float]]]] = []
    for x, y, z, mode in points:
        if stretches and stretches[-1][0] == mode:
            stretches[-1][1].append((x, y, z))
        else:
            if stretches:
                stretches[-1][1].append((x, y, z))
            stretches.append((mode, [(x, y, z)]))
    for k, (mode, pts) in enumerate(stretches):
        if len(pts) < 2:
            continue
        m = _marker("path", k, Marker.LINE_STRIP, (0.0, 0.0, 0.0), (0.03, 0.0, 0.0),
                    rgba(MODE_COLOURS[mode]), text=mode)
        m.points = [Point(x=px, y=py, z=pz) for px, py, pz in pts]
        ms.append(m)
    for m in ms:
        _stamp(m, t)
    return MarkerArray(markers=ms)


def _mode(t: float) -> str:
    return "normal_driving" if t < SWITCH_S else "wheel_walking"


def write_run(run_dir: Path, *, markers: bool = True, namespaces: tuple[str, ...] = ("",)
              ) -> Path:
    """A run folder with a 3 s bag in simulated time: markers at 10 Hz (the course once,
    the path at 2 Hz), odometry, gait state and currents at 10 Hz, a slip estimate at 1 Hz;
    the same topics under each of ``namespaces``."""
    from nav_msgs.msg import Odometry

    from exoter_msgs.msg import GaitState, MotorCurrents, SlipEstimate

    bag = run_dir / "bag"
    writer = BagWriter(bag)
    reliable = [qos_mod.make_profile()]
    latched = [qos_mod.make_profile(durability="transient_local")]
    topics = {"/ground_truth/odom": "nav_msgs/msg/Odometry",
              "/exoter_planner/gait_state": "exoter_msgs/msg/GaitState",
              "/exoter_slip_estimator/estimate": "exoter_msgs/msg/SlipEstimate",
              "/motor_currents": "exoter_msgs/msg/MotorCurrents"}
    if markers:
        topics.update({"/ground_truth/rover_markers": "visualization_msgs/msg/MarkerArray",
                       "/ground_truth/course_markers": "visualization_msgs/msg/MarkerArray",
                       "/ground_truth/path_markers": "visualization_msgs/msg/MarkerArray"})
    for ns in namespaces:
        for name, type_name in topics.items():
            writer.add_topic(ns + name, type_name, latched if "course" in name else reliable)
    if markers:
        for ns in namespaces:
            writer.write(ns + "/ground_truth/course_markers", serialize_message(course_markers()),
                         0)
    path: list[tuple[float, float, float, str]] = []
    for k in range(1, int(round(DURATION_S * 10)) + 1):
        t = k / 10
        t_ns = int(round(t * 1e9))
        x = SPEED_MPS * t
        path.append((x, 0.0, 0.24, _mode(t)))
        for ns in namespaces:
            odom = Odometry()
            _stamp(odom, t)
            odom.pose.pose.position.x, odom.pose.pose.position.z = x, 0.24
            odom.pose.pose.orientation.w = 1.0
            writer.write(ns + "/ground_truth/odom", serialize_message(odom), t_ns)
            gait = GaitState(active_mode=_mode(t), requested_mode=_mode(t))
            _stamp(gait, t)
            writer.write(ns + "/exoter_planner/gait_state", serialize_message(gait), t_ns)
            mc = MotorCurrents(total_current_a=2.5 + t, total_charge_as=3.0 * t)
            _stamp(mc, t)
            writer.write(ns + "/motor_currents", serialize_message(mc), t_ns)
            if k % 10 == 0:
                est = SlipEstimate(source="normal_driving", valid=True, sigma=0.1 * t,
                                   sigma_std=0.01)
                _stamp(est, t)
                writer.write(ns + "/exoter_slip_estimator/estimate", serialize_message(est),
                             t_ns)
            if markers:
                writer.write(ns + "/ground_truth/rover_markers",
                             serialize_message(rover_markers(x, t)), t_ns)
                if k % 5 == 0:
                    writer.write(ns + "/ground_truth/path_markers",
                                 serialize_message(path_markers(path, t)), t_ns)
    writer.close(custom_data={"exoter_time_source": "sim"})
    return run_dir


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_run(tmp_path_factory.mktemp("render") / "run")


def read_video(path: Path) -> tuple[dict, list[np.ndarray]]:
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    w, h = meta["size"]
    frames = [np.frombuffer(f, np.uint8).reshape(h, w, 3) for f in reader]
    return meta, frames


def near_colour(img: np.ndarray, hex_colour: str, min_cos: float = 0.995,
                brightness: tuple[float, float] = (0.45, 1.25)) -> np.ndarray:
    """Pixels of ``hex_colour``'s hue, lit or shaded: the direction of the RGB vector close to
    the colour's, the length within ``brightness`` of its."""
    ref = np.array(rgba(hex_colour)[:3]) * 255.0
    px = img[:, :, :3].astype(np.float64)
    norm = np.linalg.norm(px, axis=2)
    cos = (px @ ref) / np.maximum(norm * np.linalg.norm(ref), 1e-9)
    rel = norm / np.linalg.norm(ref)
    return (cos > min_cos) & (rel > brightness[0]) & (rel < brightness[1])


def expected_frames(fps: float, speed: float) -> int:
    return int(math.floor((DURATION_S - FIRST_MARKERS_S) * fps / speed + 1e-9)) + 1


# -- the video ------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def rendered(run_dir: Path, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("render-out")
    video, still = out / "run.mp4", out / "still.png"
    assert main(["render", str(run_dir), "--out", str(video), "--width", str(W),
                 "--height", str(H), "--still", str(still), "--still-at", "1.0"]) == 0
    return {"video": video, "still": still}


def test_video_has_one_frame_per_tenth_of_a_second_at_its_size(rendered):
    meta, frames = read_video(rendered["video"])
    assert tuple(meta["size"]) == (W, H)
    assert meta["fps"] == pytest.approx(10.0)
    assert len(frames) == expected_frames(10.0, 1.0) == 30
    assert not list(rendered["video"].parent.glob(".*partial*"))


def test_rover_is_in_view_by_its_chassis_colour(rendered):
    _, frames = read_video(rendered["video"])
    for k in (0, len(frames) // 2, len(frames) - 1):
        gold = near_colour(frames[k], CHASSIS_COLOUR, min_cos=0.99)
        assert gold.sum() > 0.01 * W * H, f"frame {k}: {gold.sum()} chassis pixels"
        ys, xs = np.nonzero(gold)
        # the chase camera keeps it near the middle
        assert 0.25 * W < xs.mean() < 0.75 * W and 0.2 * H < ys.mean() < 0.8 * H
        # and the wheels are dark under it
        assert near_colour(frames[k], WHEEL_COLOUR, min_cos=0.98,
                           brightness=(0.3, 2.0)).sum() > 0.002 * W * H


def test_still_shows_the_state_at_its_time(rendered):
    img = np.asarray(Image.open(rendered["still"]).convert("RGB"))
    assert img.shape == (H, W, 3)
    assert near_colour(img, CHASSIS_COLOUR).sum() > 0.01 * W * H
    # at 1.0 s the mode is normal driving: its swatch is in the panel, wheel walking's not
    panel = img[: H // 3, : W // 2]
    assert near_colour(panel, MODE_COLOURS["normal_driving"]).sum() > 10
    assert near_colour(panel, MODE_COLOURS["wheel_walking"]).sum() == 0


def test_speed_and_fps_set_the_frame_count(run_dir, tmp_path):
    out = tmp_path / "fast.mp4"
    assert main(["render", str(run_dir), "--out", str(out), "--width", "128", "--height", "96",
                 "--speed", "2", "--fps", "5"]) == 0
    meta, frames = read_video(out)
    assert tuple(meta["size"]) == (128, 96)
    assert len(frames) == expected_frames(5.0, 2.0) == 8
    # --force overwrites; without it the file is kept
    before = out.read_bytes()
    assert main(["render", str(run_dir), "--out", str(out), "--width", "128", "--height", "96",
                 "--speed", "20"]) == 2
    assert out.read_bytes() == before
    assert main(["render", str(run_dir), "--out", str(out), "--width", "128", "--height", "96",
                 "--speed", "20", "--force"]) == 0
    assert len(read_video(out)[1]) == expected_frames(10.0, 20.0) == 2


def test_worker_process_draws_the_same_frames(run_dir, tmp_path):
    """The solids drawn in a worker process (long runs) and in this one (short ones) give the
    same pixels: compared on the stills (PNG, lossless)."""
    from exoter_viz.render import RenderOptions, render_run

    stills = {}
    for workers in (0, 1):
        still = tmp_path / f"still{workers}.png"
        result = render_run(run_dir, tmp_path / f"v{workers}.mp4", RenderOptions(
            width=W, height=H, speed=4.0, still=still, workers=workers))
        assert result.frames == expected_frames(10.0, 4.0)
        stills[workers] = np.asarray(Image.open(still))
    assert np.array_equal(stills[0], stills[1])


# -- the parts ------------------------------------------------------------------------------
def test_marker_store_follows_add_delete_deleteall_and_lifetime():
    from exoter_viz.render.markers import ADD, CUBE, DELETE, DELETEALL, Marker, MarkerStore

    def m(ns: str, mid: int, action: int = ADD, lifetime_ns: int = 0) -> Marker:
        return Marker(ns, mid, CUBE, action, (0.0, 0.0, float(mid)), (0, 0, 0, 1),
                      (1, 1, 1), (1, 0, 0, 1), lifetime_ns=lifetime_ns)

    store = MarkerStore()
    store.apply([m("a", 1), m("a", 2), m("b", 1)], 0)
    assert sorted(x.key for x in store) == [("a", 1), ("a", 2), ("b", 1)]
    store.apply([m("a", 1, DELETE), m("c", 1, lifetime_ns=500)], 10)
    assert sorted(x.key for x in store) == [("a", 2), ("b", 1), ("c", 1)]
    store.expire(510)
    assert store.get(("c", 1)) is not None
    store.expire(511)
    assert store.get(("c", 1)) is None
    store.apply([m("a", 0, DELETEALL)], 20)
    assert [x.key for x in store] == [("b", 1)]
    store.apply([m("", 0, DELETEALL)], 30)
    assert len(store) == 0


def test_sub_window_matches_the_full_image_and_the_ground_hides_a_sunk_wheel():
    import pybullet as pb

    from exoter_viz.render.camera import Camera, gl_list, look_at, perspective
    from exoter_viz.render.frame import composite
    from exoter_viz.render.markers import ADD, CUBE, CYLINDER, Marker
    from exoter_viz.render.painter import occluders, slab_of
    from exoter_viz.render.solids import SolidScene

    w, h = 200, 120
    cam = Camera(look_at((-0.45, -0.55, 0.35), (0.0, 0.0, 0.03)),
                 perspective(45, w / h, 0.05, 50), w, h, 0.05, 50)
    q = (math.sin(math.pi / 4), 0.0, 0.0, math.cos(math.pi / 4))
    # a black wheel of radius 0.07 whose centre is 0.03 m above the ground's top (z = 0)
    wheel = Marker("r", 0, CYLINDER, ADD, (0.0, 0.0, 0.03), q, (0.14, 0.14, 0.1),
                   (0.0, 0.0, 0.0, 1.0))
    ground = Marker("g", 0, CUBE, ADD, (0.0, 0.0, -0.05), (0, 0, 0, 1), (2.0, 2.0, 0.1),
                    (1.0, 1.0, 1.0, 1.0))
    with SolidScene() as scene:
        scene.sync([wheel])
        sub = scene.render(cam)
        assert sub is not None and (sub.x1 - sub.x0) < w and (sub.y1 - sub.y0) < h
        # the window is the part of pybullet's own full image that the wheel covers
        ref = pb.getCameraImage(w, h, gl_list(cam.view), gl_list(cam.proj),
                                renderer=pb.ER_TINY_RENDERER,
                                physicsClientId=scene._client)
        ref_depth = np.asarray(ref[3], np.float32).reshape(h, w)
        drawn_ref = ref_depth < 1.0 - 1e-6
        drawn_sub = np.isfinite(sub.depth)
        assert np.array_equal(drawn_ref[sub.y0:sub.y1, sub.x0:sub.x1], drawn_sub)
        assert drawn_ref.sum() == drawn_sub.sum()
        # composited over a white frame with and without the ground: the part below z = 0
        # is hidden by it
        with_ground = np.full((h, w, 3), 255, np.uint8)
        composite(with_ground, sub, cam, occluders([slab_of(ground)]))
        without = np.full((h, w, 3), 255, np.uint8)
        composite(without, sub, cam, occluders([]))
        dark_with = (with_ground.sum(axis=2) < 200).sum()
        dark_without = (without.sum(axis=2) < 200).sum()
        # 0.04 of the 0.14 m diameter is sunk: about a fifth of the disc, seen from above
        assert 0.6 * dark_without < dark_with < 0.95 * dark_without


# -- mistakes -------------------------------------------------------------------------------
def _error(capsys: pytest.CaptureFixture[str], argv: list[str]) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "\n" not in err and "Traceback" not in err
    return err


def test_missing_run_folder_or_bag(tmp_path, capsys):
    out = str(tmp_path / "v.mp4")
    assert "no run folder" in _error(capsys, ["render", str(tmp_path / "nope"), "--out", out])
    (tmp_path / "empty").mkdir()
    assert "has no bag" in _error(capsys, ["render", str(tmp_path / "empty"), "--out", out])
    (tmp_path / "broken" / "bag").mkdir(parents=True)
    assert "metadata.yaml" in _error(capsys, ["render", str(tmp_path / "broken"), "--out", out])
    assert not (tmp_path / "v.mp4").exists()


def test_bag_without_the_markers(tmp_path, capsys):
    run = write_run(tmp_path / "old", markers=False)
    err = _error(capsys, ["render", str(run), "--out", str(tmp_path / "v.mp4")])
    assert "/ground_truth/rover_markers" in err
    assert not list(tmp_path.glob("*.mp4"))


def test_namespaced_rovers(tmp_path, capsys):
    """The rover's namespace is found when the bag holds one; with several, --namespace picks."""
    one = write_run(tmp_path / "one", namespaces=("/rover1",))
    assert main(["render", str(one), "--out", str(tmp_path / "one.mp4"), "--width", "128",
                 "--height", "96", "--speed", "10"]) == 0
    assert len(read_video(tmp_path / "one.mp4")[1]) == expected_frames(10.0, 10.0)
    two = write_run(tmp_path / "two", namespaces=("/rover1", "/rover2"))
    base = ["render", str(two), "--out", str(tmp_path / "two.mp4"), "--width", "128",
            "--height", "96", "--speed", "10"]
    assert "several rovers (/rover1, /rover2)" in _error(capsys, base)
    assert "no /rover3/ground_truth/rover_markers" in _error(capsys, [*base, "--namespace",
                                                                       "rover3"])
    assert main([*base, "--namespace", "/rover2"]) == 0


def test_bad_outputs_and_options(run_dir, tmp_path, capsys):
    base = ["render", str(run_dir)]
    (tmp_path / "taken.mp4").write_bytes(b"keep")
    assert "exists" in _error(capsys, [*base, "--out", str(tmp_path / "taken.mp4")])
    assert (tmp_path / "taken.mp4").read_bytes() == b"keep"
    (tmp_path / "a_file").write_text("")
    assert "cannot write" in _error(capsys, [*base, "--out", str(tmp_path / "a_file" / "v.mp4")])
    assert ".mp4" in _error(capsys, [*base, "--out", str(tmp_path / "v.avi")])
    out = ["--out", str(tmp_path / "v.mp4")]
    assert "even" in _error(capsys, [*base, *out, "--width", "321"])
    assert "outside the run" in _error(
        capsys, [*base, *out, "--still", str(tmp_path / "s.png"), "--still-at", "99"])
    assert "--still" in _error(capsys, [*base, *out, "--still-at", "1"])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file", "taken.mp4"]


@pytest.mark.parametrize("fps", ["0", "-5", "nan", "ten", "1000"])
def test_bad_fps_is_a_usage_error(run_dir, tmp_path, capsys, fps):
    with pytest.raises(SystemExit) as exc:
        main(["render", str(run_dir), "--out", str(tmp_path / "v.mp4"), "--fps", fps])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "argument --fps" in err and "Traceback" not in err
    assert not (tmp_path / "v.mp4").exists()
