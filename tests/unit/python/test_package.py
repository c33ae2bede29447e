"""libs/python/landsim (issue 16, docs/python.md) against real run folders: a short in-process run, a short
distributed one of the default scenario and a two-run campaign, made here by $LANDSIM (ctest gives the build's). load_run must give the
writers' numbers exactly (each cell parsed by float(), which gives back the double the writer printed)."""
import csv
import html.parser
import json
import math
import os
import re
import signal
import sqlite3
import subprocess

import pytest

import landsim

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
SCENARIO = os.path.join(SOURCE, "deploy", "scenarios", "default.yaml")


def run_landsim(folder, *extra):
    """`landsim run` of 3 s of the default scenario into `folder`."""
    return landsim_command("run", SCENARIO, "--out", str(folder), "--quiet", "--set", 'end.time="3 s"', *extra, folder=folder)


def run_grouped(command, timeout=120):
    """Runs `command`, which must succeed, in a process group of its own that is killed if it overruns; its stdout."""
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        out, err = process.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        pytest.fail(f"{' '.join(command)} did not end in {timeout} s")
    assert process.returncode == 0, f"{' '.join(command)}: exit {process.returncode}\n{err[-2000:]}"
    return out


def landsim_command(*args, folder):
    """`landsim ARGS…` (see run_grouped); returns `folder`."""
    run_grouped([os.environ["LANDSIM"], *args])
    return str(folder)


@pytest.fixture(scope="module")
def in_process(tmp_path_factory):
    return run_landsim(tmp_path_factory.mktemp("in_process"), "--in-process")


@pytest.fixture(scope="module")
def distributed(tmp_path_factory):
    return run_landsim(tmp_path_factory.mktemp("distributed"))


def cells(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def assert_exact(frame, path):
    """Every numeric cell of `frame` is the double the CSV's text gives, bit for bit."""
    header, rows = cells(path)
    assert list(frame.columns) == header
    assert len(frame) == len(rows)
    for j, column in enumerate(header):
        values = frame[column].tolist()
        if frame[column].dtype.kind not in "fi":
            continue
        for i, row in enumerate(rows):
            expected = float(row[j])
            got = float(values[i])
            assert got == expected or (math.isnan(got) and math.isnan(expected)), f"{path} row {i + 2} {column}: {got!r} != {row[j]}"


def test_load_run_gives_the_frames_numbers_exactly_with_their_units(in_process):
    run = landsim.load_run(in_process)
    assert run.summary is not None and run.manifest["mode"] == "in-process"
    assert len(run.vehicles) == len(run.manifest["vehicles"]) == 1
    v = run.vehicle(1)
    assert v.name == run.manifest["vehicles"][0]["name"]
    assert len(v.frames) >= 300  # 3 s at 100 Hz
    assert_exact(v.frames, os.path.join(in_process, "vehicle_1.csv"))
    u = v.frames.attrs["units"]
    assert (u["t"], u["Xg"], u["theta"], u["wz1"], u["density"]) == ("s", "m", "rad", "rad/s", "kg/m^3")
    assert set(u) == set(v.frames.columns)


def test_load_run_reads_the_recorders_topic_files_exactly(distributed):
    run = landsim.load_run(distributed)
    assert run.manifest["mode"] == "distributed"
    for name in ("vehicle_state", "air_data", "controls", "events"):
        assert name in run.topics, f"{name}.csv not read"
        assert_exact(run.topics[name], os.path.join(distributed, f"{name}.csv"))
    # The recorder's frames are the topics' samples: the state of every step the frame file has.
    frames = run.vehicle(1).frames
    states = run.topics["vehicle_state"]
    states = states[(states["vehicle"] == 1) & (states["step"] >= 0)].sort_values("step")
    joined = frames.merge(states, on="step", suffixes=("", "_topic"))
    assert len(joined) == len(frames)
    assert (joined["Xg"] == joined["Xg_topic"]).all() and (joined["theta"] == joined["theta_topic"]).all()
    assert "ready" in set(run.topics["events"]["kind"])


def test_the_recording_decodes_by_its_own_idl_to_the_recorders_rows_exactly(distributed):
    """recording.db (docs/recording.md) read with the IDL it holds: every topic decodes, every payload to its last
    byte, and the states are the rows of vehicle_state.csv, double for double."""
    run = landsim.load_run(distributed)
    recording = run.recording()
    for name in ("landsim/vehicle_state", "landsim/air_data", "landsim/controls", "landsim/event", "landsim/step_grant",
                 "landsim/run_config", "landsim/summary", "landsim/vehicle_end"):
        assert name in recording and len(recording[name]) > 0, name
    decoded = recording["landsim/vehicle_state"].drop(columns=["timestamp"])
    csv_rows = run.topics["vehicle_state"]
    assert len(decoded) == len(csv_rows)
    key = lambda frame: frame.sort_values(list(frame.columns[:3]) + [frame.columns[17]]).reset_index(drop=True)
    a, b = key(decoded), key(csv_rows)
    for j in range(len(a.columns) - 1):  # by position: the CSV names the state x Vx1…Zg, the IDL x[0]…x[11]
        got, expected = a.iloc[:, j].astype(float).tolist(), b.iloc[:, j].astype(float).tolist()
        assert got == expected, f"column {a.columns[j]} / {b.columns[j]}"
    assert [e or "none" for e in a.iloc[:, -1]] == b.iloc[:, -1].tolist()  # the CSV's "none": no source (the trim)
    assert recording["landsim/run_config"]["run_id"].iloc[0] == run.manifest["run"]
    assert (recording["landsim/vehicle_state"]["timestamp"] > 1.7e18).all()


def test_a_payload_that_disagrees_with_its_idl_is_refused():
    from landsim.recording import decode, parse_idl
    structs = parse_idl("module m { struct S { @key unsigned long a; double x[2]; string<8> s; }; };")
    good = bytes([0, 1, 0, 0]) + (7).to_bytes(4, "little") + bytes(4) + struct_doubles(1.5, -0.0) + \
        (3).to_bytes(4, "little") + b"hi\0" + bytes(1)
    assert decode(good, "m::S", structs) == {"a": 7, "x": [1.5, -0.0], "s": "hi"}
    with pytest.raises(ValueError, match="bytes after the sample"):
        decode(good + bytes(8), "m::S", structs)
    with pytest.raises(ValueError, match="not a plain CDR payload"):
        decode(bytes([0, 7, 0, 0]) + good[4:], "m::S", structs)


def test_the_ros2_msg_files_follow_the_idl(tmp_path):
    """`python3 -m landsim msg idl OUT` (docs/topic-contract.md "ROS 2 names"): a .msg a struct, the IDL's fields in
    its order with ROS 2's types, so a ROS 2 package of them decodes a `landsim run --ros2`."""
    out = subprocess.run(["/usr/bin/python3", "-m", "landsim", "msg", os.path.join(SOURCE, "idl"), str(tmp_path)],
                         capture_output=True, text=True, timeout=60, check=True).stdout.split()
    idl = "".join(open(os.path.join(SOURCE, "idl", f), encoding="utf-8").read() for f in os.listdir(os.path.join(SOURCE, "idl")) if f.endswith(".idl"))
    assert sorted(out) == sorted(f"{n}.msg" for n in re.findall(r"struct (\w+) \{", idl))
    assert (tmp_path / "VehicleState.msg").read_text() == (
        "uint32 vehicle\nint64 step\nfloat64 t\nfloat64[12] x\nfloat64 gear_height\nfloat64 climb_rate\n"
        "bool touchdown\nfloat64[4] u\nstring<=16 engaged\n")
    assert (tmp_path / "VehicleStateBatch.msg").read_text() == "VehicleState[<=64] items\n"


def test_the_ros2_bag_of_a_run_is_its_recording_in_ros_conventions(distributed, tmp_path):
    """`landsim bag RUN OUT` (docs/recording.md "A ROS 2 bag"): rosbag2's folder — OUT.db3 and metadata.yaml version
    5 — with ROS 2's topic and type names, each topic's QoS from the profile it was written with, the types as
    .msg text, and recording.db's payloads byte for byte, counted right in the metadata."""
    import yaml
    out = tmp_path / "bag"
    landsim_command("bag", distributed, str(out), folder=out)
    meta = yaml.safe_load((out / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert (meta["version"], meta["storage_identifier"], meta["relative_file_paths"]) == (5, "sqlite3", ["bag.db3"])
    src = sqlite3.connect(os.path.join(distributed, "recording.db"))
    bag = sqlite3.connect(str(out / "bag.db3"))
    assert meta["message_count"] == bag.execute("SELECT count(*) FROM messages").fetchone()[0] > 0
    assert meta["files"][0]["message_count"] == meta["message_count"]
    by_name = {t["topic_metadata"]["name"]: t for t in meta["topics_with_message_count"]}
    state = by_name["/landsim/vehicle_state"]
    assert state["topic_metadata"]["type"] == "landsim/msg/VehicleState"
    assert state["topic_metadata"]["serialization_format"] == "cdr"
    # The step profile: reliable, volatile, keep all; the configuration's: transient local, keep last 100.
    step_qos = yaml.safe_load(state["topic_metadata"]["offered_qos_profiles"])[0]
    assert (step_qos["reliability"], step_qos["durability"], step_qos["history"]) == (1, 2, 2)
    config_qos = yaml.safe_load(by_name["/landsim/run_config"]["topic_metadata"]["offered_qos_profiles"])[0]
    assert (config_qos["durability"], config_qos["history"], config_qos["depth"]) == (1, 1, 100)
    for name, topic in by_name.items():
        (n,) = bag.execute("SELECT count(*) FROM messages m JOIN topics t ON t.id = m.topic_id WHERE t.name = ?",
                           (name,)).fetchone()
        assert topic["message_count"] == n, name
    # The same bytes, in the same order, as the recording's.
    assert bag.execute("SELECT topic_id, timestamp, data FROM messages ORDER BY id").fetchall() == \
        src.execute("SELECT topic_id, timestamp, data FROM messages ORDER BY id").fetchall()
    (definition,) = bag.execute("SELECT encoded_message_definition FROM message_definitions WHERE topic_type = ? "
                                "AND encoding = 'ros2msg'", ("landsim/msg/VehicleState",)).fetchone()
    assert definition.startswith("uint32 vehicle\nint64 step\nfloat64 t\nfloat64[12] x\n")
    assert "timestamp_idx" in {r[0] for r in bag.execute("SELECT name FROM sqlite_master WHERE type = 'index'")}
    with pytest.raises(subprocess.CalledProcessError):  # into a folder that exists: refused, as ros2 bag record does
        subprocess.run([os.environ["LANDSIM"], "bag", distributed, str(out)], capture_output=True, timeout=60, check=True)


def test_the_engaged_spans_are_where_vehicle_state_names_the_pilot():
    import pandas as pd
    from landsim.report import engaged_spans
    run = landsim.Run("r", {}, None)
    run.topics["vehicle_state"] = pd.DataFrame({
        "vehicle": [1] * 6 + [2], "step": [-1, 0, 1, 2, 3, 4, 0], "t": [0.0, 0.0, 0.1, 0.2, 0.3, 0.4, 0.0],
        "engaged": ["", "autopilot", "pilot", "pilot", "autopilot", "pilot", "pilot"]})
    assert engaged_spans(run, 1) == [(0.1, 0.3), (0.4, 0.4)]
    assert engaged_spans(run, 2) == [(0.0, 0.0)]
    assert engaged_spans(landsim.Run("r", {}, None), 1) == []  # in process: no topic files


def struct_doubles(*values):
    import struct
    return struct.pack("<" + "d" * len(values), *values)


def test_a_run_folder_without_a_manifest_is_refused_by_name(tmp_path):
    with pytest.raises(FileNotFoundError, match=str(tmp_path)):
        landsim.load_run(str(tmp_path))


def test_plot_approach_writes_a_png(in_process, tmp_path):
    path = tmp_path / "approach.png"
    landsim.plot_approach(landsim.load_run(in_process), str(path))
    with open(path, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert path.stat().st_size > 20000


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.images, self.text = [], []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.images.append(dict(attrs)["src"])

    def handle_data(self, data):
        self.text.append(data)


def test_landsim_report_writes_a_page_whose_every_image_is_a_png_of_the_folder(distributed):
    done = subprocess.run([os.environ["LANDSIM"], "report", distributed], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    path = done.stdout.strip()
    assert path == os.path.join(distributed, "report.html")
    page = Page()
    with open(path, encoding="utf-8") as f:
        page.feed(f.read())
    assert {"report_approach.png", "report_deviations.png", "report_attitude.png", "report_controls.png"} <= set(page.images)
    for image in page.images:
        with open(os.path.join(distributed, image), "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", image
    summary = json.load(open(os.path.join(distributed, "summary.json")))
    assert summary["vehicles"][0]["name"] in "".join(page.text)


def test_landsim_report_refuses_a_folder_that_is_not_a_run(tmp_path):
    done = subprocess.run([os.environ["LANDSIM"], "report", str(tmp_path)], capture_output=True, text=True, timeout=60)
    assert done.returncode != 0
    assert "no manifest.json" in done.stderr and str(tmp_path) in done.stderr


def test_the_report_renders_in_headless_chromium_with_every_image_loaded(distributed, tmp_path):
    """report.html opened by Debian's chromium, headless, in a network namespace of its own with nothing but a loopback
    (it reaches for no address): the page's own count of loaded images (its load handler) equals its images, and the
    screenshot is a picture."""
    done = subprocess.run([os.environ["LANDSIM"], "report", distributed], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    page = "file://" + done.stdout.strip()
    browser = ["unshare", "--net", "chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=10000", "--window-size=1280,5000"]

    dom = run_grouped([*browser, "--dump-dom", page])
    images = re.search(r'data-images="(\d+)"', dom)
    loaded = re.search(r'data-loaded="(\d+)"', dom)
    assert images and loaded, "the page's load handler did not run: " + dom[-500:]
    assert int(images.group(1)) >= 4
    assert loaded.group(1) == images.group(1), f"{loaded.group(1)} of {images.group(1)} images loaded"
    shot = tmp_path / "report.png"
    run_grouped([*browser, f"--screenshot={shot}", page])
    with open(shot, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert shot.stat().st_size > 50000


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    folder = tmp_path_factory.mktemp("campaign")
    return landsim_command("campaign", os.path.join(SOURCE, "deploy", "campaigns", "four_variants.yaml"), "--out", str(folder),
                           "--runs", "2", "--parallel", "2", "--force", folder=folder)


def test_load_campaign_gives_the_tables_as_sqlite_stores_them(campaign):
    c = landsim.load_campaign(campaign)
    with sqlite3.connect(os.path.join(campaign, "campaign.db")) as db:
        cursor = db.execute("select * from runs")
        columns = [d[0] for d in cursor.description]
        rows = cursor.fetchall()
    assert list(c.runs.columns) == columns and len(c.runs) == len(rows) == 2 * 4  # two runs of four variants
    for i, row in enumerate(rows):
        for column, stored in zip(columns, row):
            got = c.runs[column].iloc[i]
            assert got == stored or (isinstance(stored, float) and math.isnan(stored) and math.isnan(got)), (column, i)
    assert c.runs.attrs["units"]["sink_rate_mps"] == "m/s" and c.runs.attrs["units"]["pass_all"] == "1"
    assert list(c.columns["name"]) == columns  # the schema, a row a column in the table's order
    assert c.column("touchdown.sink_rate")["name"] == "sink_rate_mps" and c.column("criterion.all")["role"] == "criterion"
    assert c.of_role("dispersion") == columns[5:columns.index("sink_rate_mps")]
    assert c.info["runs"] == "2" and len(c.summary) > 0 and len(c.limits) > 0
    assert os.path.exists(os.path.join(c.run_folder(1), "scenario.yaml"))


def test_a_folder_without_a_campaign_is_refused_by_name(tmp_path):
    with pytest.raises(FileNotFoundError, match="no campaign.db"):
        landsim.load_campaign(str(tmp_path))
