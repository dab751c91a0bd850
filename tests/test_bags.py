"""Claims about exo_gait.bags (which writes and reads with rosbags), checked with a different
library as the oracle: the mcap reader with mcap-ros2-support's decoder."""
from __future__ import annotations

import subprocess
import sys
import warnings

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rclpy.serialization import deserialize_message, serialize_message
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray, MultiArrayDimension

from exo_gait import bags
from exo_gait.bags import (
    CLOCK_TOPIC,
    EXCITATION_TOPIC,
    JOINT_STATES_TOPIC,
    LEG_STATES_TOPIC,
    BagError,
    BagReader,
    BagTruncatedWarning,
    BagWriter,
    T,
    read_gait_bag,
    read_joint_states,
    write_gait_bag,
)
from exo_gait.physics.model import DOF_NAMES, MUSCLE_NAMES

TYPES = bags.TYPESTORE.types


def _gait(T=200, seed=0, dt=0.005):
    rng = np.random.default_rng(seed)
    t = np.arange(T) * dt
    return (t, rng.normal(size=(T, 9)), rng.normal(size=(T, 9)) * 3,
            rng.uniform(size=(T, 14)), rng.integers(0, 5, size=(T, 2)))


def _independent_read(path):
    """{topic: [(log_time_ns, decoded message)]} as the mcap reader with mcap-ros2-support's
    decoder reads the bag's MCAP file (from its ros2msg schemas, not from rosbags' typestore)."""
    out = {}
    (mcap_file,) = path.glob("*.mcap")
    with open(mcap_file, "rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        for _schema, channel, message, decoded in reader.iter_decoded_messages(log_time_order=True):
            out.setdefault(channel.topic, []).append((message.log_time, decoded))
    return out


@pytest.fixture
def gait_bag(tmp_path):
    t, q, qd, e, ls = _gait()
    path = write_gait_bag(tmp_path / "gait", t, q, qd, e, ls)
    return path, (t, q, qd, e, ls)


# ---------------------------------------------------------------------------------------------
# Written bags as an independent reader sees them
# ---------------------------------------------------------------------------------------------
def test_gait_bag_read_by_the_mcap_reader_gives_exactly_the_written_values(gait_bag):
    path, (t, q, qd, e, ls) = gait_bag
    got = _independent_read(path)
    ns = [bags.seconds_to_ns(x) for x in t]
    js = got[JOINT_STATES_TOPIC]
    assert [ts for ts, _ in js] == ns
    assert all(list(m.name) == list(DOF_NAMES) for _, m in js)
    assert np.array_equal(np.array([m.position for _, m in js]), q)
    assert np.array_equal(np.array([m.velocity for _, m in js]), qd)
    assert [m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for _, m in js] == ns
    assert [m.clock.sec * 10**9 + m.clock.nanosec for _, m in got[CLOCK_TOPIC]] == ns
    exc = got[EXCITATION_TOPIC]
    assert np.array_equal(np.array([m.data for _, m in exc]), e)
    assert all(m.layout.dim[0].label.split(",") == list(MUSCLE_NAMES) and m.layout.dim[0].size == 14
               for _, m in exc)
    legs = got[LEG_STATES_TOPIC]
    assert np.array_equal(np.array([m.data for _, m in legs]), ls)
    assert all(m.layout.dim[0].label == "r,l" for _, m in legs)


def test_metadata_yaml_counts_match_the_messages_the_mcap_file_holds(gait_bag):
    path, (t, *_rest) = gait_bag
    meta = yaml.safe_load((path / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["version"] == 9 and meta["storage_identifier"] == "mcap"
    counts = {x["topic_metadata"]["name"]: x["message_count"] for x in meta["topics_with_message_count"]}
    assert counts == {CLOCK_TOPIC: len(t), JOINT_STATES_TOPIC: len(t), EXCITATION_TOPIC: len(t),
                      LEG_STATES_TOPIC: len(t)}
    assert meta["message_count"] == 4 * len(t) == meta["files"][0]["message_count"]
    assert meta["duration"]["nanoseconds"] == bags.seconds_to_ns(t[-1])
    assert meta["relative_file_paths"] == [meta["files"][0]["path"]]
    assert all(x["topic_metadata"]["type_description_hash"].startswith("RIHS01_")
               for x in meta["topics_with_message_count"])
    (mcap_file,) = path.glob("*.mcap")
    with open(mcap_file, "rb") as stream:
        summary = make_reader(stream).get_summary()
    by_channel = {summary.channels[c].topic: n for c, n in summary.statistics.channel_message_counts.items()}
    assert by_channel == counts and summary.statistics.message_count == 4 * len(t)
    assert summary.statistics.message_end_time - summary.statistics.message_start_time == bags.seconds_to_ns(t[-1])


def test_mcap_file_has_ros2_profile_cdr_messages_and_full_ros2msg_definitions(gait_bag):
    path, _ = gait_bag
    (mcap_file,) = path.glob("*.mcap")
    with open(mcap_file, "rb") as stream:
        reader = make_reader(stream)
        assert reader.get_header().profile == "ros2"
        summary = reader.get_summary()
    assert {c.message_encoding for c in summary.channels.values()} == {"cdr"}
    schemas = {s.name: s for s in summary.schemas.values()}
    assert {s.encoding for s in schemas.values()} == {"ros2msg"}
    joint_state = schemas["sensor_msgs/msg/JointState"].data.decode()
    assert "float64[] position" in joint_state
    assert f"{'=' * 80}\nMSG: std_msgs/Header\n" in joint_state
    assert f"{'=' * 80}\nMSG: builtin_interfaces/Time\n" in joint_state
    layout = schemas["std_msgs/msg/Float64MultiArray"].data.decode()
    assert "MSG: std_msgs/MultiArrayLayout" in layout and "MSG: std_msgs/MultiArrayDimension" in layout


def test_read_gait_bag_returns_the_written_arrays_exactly_and_times_to_the_nanosecond(gait_bag):
    path, (t, q, qd, e, ls) = gait_bag
    rec = read_gait_bag(path)
    assert np.array_equal(rec.q, q) and np.array_equal(rec.qd, qd)
    assert np.array_equal(rec.excitation, e)
    assert rec.leg_state.dtype.kind == "i" and np.array_equal(rec.leg_state, ls)
    assert [bags.seconds_to_ns(x) for x in rec.t] == [bags.seconds_to_ns(x) for x in t]
    assert np.max(np.abs(rec.t - t)) <= 1e-9


def test_gait_bag_without_excitation_and_leg_states_reads_back_as_none(tmp_path):
    t, q, qd, _, _ = _gait(T=10)
    rec = read_gait_bag(write_gait_bag(tmp_path / "bare", t, q, qd))
    assert rec.excitation is None and rec.leg_state is None
    assert set(BagReader(tmp_path / "bare").topics) == {CLOCK_TOPIC, JOINT_STATES_TOPIC}
    assert np.array_equal(rec.q, q)


def test_read_gait_bag_holds_slower_topics_and_drops_samples_before_their_first_message(tmp_path):
    rng = np.random.default_rng(3)
    q = rng.normal(size=(10, 9))
    exc = rng.uniform(size=(5, 14))
    with BagWriter(tmp_path / "rates") as bag:
        bag.add_topic(JOINT_STATES_TOPIC, bags.JOINT_STATES_TYPE)
        bag.add_topic(EXCITATION_TOPIC, bags.EXCITATION_TYPE)
        for k in range(10):  # joint states every 1 ms from 0 ms, excitations every 2 ms from 1 ms
            bag.write(JOINT_STATES_TOPIC, k * 10**6, T.JointState(
                header=T.Header(stamp=bags.stamp_from_ns(k * 10**6), frame_id=""), name=list(DOF_NAMES),
                position=q[k], velocity=q[k], effort=np.zeros(0)))
        for k in range(5):
            bag.write(EXCITATION_TOPIC, (2 * k + 1) * 10**6,
                      T.Float64MultiArray(layout=bags.labelled_layout(MUSCLE_NAMES), data=exc[k]))
    rec = read_gait_bag(tmp_path / "rates")
    assert np.array_equal(rec.q, q[1:])
    assert np.array_equal(rec.excitation, exc[[0, 0, 1, 1, 2, 2, 3, 3, 4]])


def test_read_joint_states_reorders_columns_by_joint_name(tmp_path):
    order = [4, 0, 8, 1, 7, 2, 6, 3, 5]
    with BagWriter(tmp_path / "shuffled") as bag:
        bag.add_topic(JOINT_STATES_TOPIC, bags.JOINT_STATES_TYPE)
        bag.write(JOINT_STATES_TOPIC, 5, T.JointState(
            header=T.Header(stamp=bags.stamp_from_ns(0), frame_id=""), name=[DOF_NAMES[i] for i in order],
            position=np.array(order, dtype=float), velocity=-np.array(order, dtype=float), effort=np.zeros(0)))
    t, pos, vel, names, log_ns = read_joint_states(tmp_path / "shuffled")
    assert names == DOF_NAMES
    assert np.array_equal(pos, np.arange(9.0)[None]) and np.array_equal(vel, -np.arange(9.0)[None])
    assert log_ns.tolist() == [5]


def test_messages_come_back_in_time_order_whatever_the_write_order(tmp_path):
    with BagWriter(tmp_path / "order") as bag:
        bag.add_topic("/a", "std_msgs/msg/Float64")
        bag.add_topic("/b", "std_msgs/Float64")
        for ts, topic in [(30, "/a"), (10, "/b"), (20, "/a"), (0, "/b")]:
            bag.write(topic, ts, T.Float64(data=float(ts)))
    got = [(topic, ts, msg.data) for topic, ts, msg in BagReader(tmp_path / "order").messages()]
    assert got == [("/b", 0, 0.0), ("/b", 10, 10.0), ("/a", 20, 20.0), ("/a", 30, 30.0)]
    assert [ts for _, ts, _ in BagReader(tmp_path / "order").messages(["/a"])] == [20, 30]


def test_extra_topics_are_written_alongside_the_gait(tmp_path):
    t, q, qd, _, _ = _gait(T=3)
    empty = bags.labelled_layout(["a", "b", "c", "d"])
    msgs = [(bags.seconds_to_ns(x), T.Float64MultiArray(layout=empty, data=np.array([1.0, 2.0, 3.0, k])))
            for k, x in enumerate(t)]
    status = TYPES["diagnostic_msgs/msg/DiagnosticStatus"](
        level=1, name="dtw", message="", hardware_id="",
        values=[TYPES["diagnostic_msgs/msg/KeyValue"](key="distance", value="0.5")])
    report = TYPES["diagnostic_msgs/msg/DiagnosticArray"](header=T.Header(stamp=T.Time(sec=1, nanosec=2), frame_id=""),
                                                           status=[status])
    path = write_gait_bag(tmp_path / "extra", t, q, qd, extra_topics={
        bags.COMMAND_TOPIC: (bags.COMMAND_TYPE, msgs),
        bags.EVALUATION_TOPIC: (bags.EVALUATION_TYPE, [(7, report)]),
    })
    got = _independent_read(path)
    assert [list(m.data) for _, m in got[bags.COMMAND_TOPIC]] == [[1.0, 2.0, 3.0, float(k)] for k in range(3)]
    ((ts, diag),) = got[bags.EVALUATION_TOPIC]
    assert ts == 7 and (diag.header.stamp.sec, diag.header.stamp.nanosec) == (1, 2)
    assert (diag.status[0].level, diag.status[0].values[0].key, diag.status[0].values[0].value) == (1, "distance", "0.5")


# ---------------------------------------------------------------------------------------------
# Serialized messages from rclpy (the recorder's path)
# ---------------------------------------------------------------------------------------------
def _joint_state_msg(k):
    msg = JointState()
    msg.header.stamp.sec, msg.header.stamp.nanosec = k, 1000 * k
    msg.name = list(DOF_NAMES)
    msg.position = [0.1 * k + i for i in range(9)]
    msg.velocity = [-0.3 * k - i for i in range(9)]
    return msg


def test_rclpy_serialized_messages_are_stored_unchanged_and_decode_equal(tmp_path):
    sent = [_joint_state_msg(k) for k in range(5)]
    raw = [serialize_message(m) for m in sent]
    with BagWriter(tmp_path / "rec") as bag:
        bag.add_topic(JOINT_STATES_TOPIC, bags.JOINT_STATES_TYPE)
        for k, data in enumerate(raw):
            bag.write_serialized(JOINT_STATES_TOPIC, 10**9 * k, data)
    stored = [data for _, _, data in BagReader(tmp_path / "rec").raw_messages()]
    assert stored == raw
    assert [deserialize_message(d, JointState) for d in stored] == sent
    ours = [m for _, _, m in BagReader(tmp_path / "rec").messages()]
    assert [list(m.velocity) for m in ours] == [list(m.velocity) for m in sent]
    assert [(m.header.stamp.sec, m.header.stamp.nanosec) for m in ours] == [(k, 1000 * k) for k in range(5)]


def test_rclpy_serialized_messages_written_serialized_are_read_equal_by_the_mcap_reader(tmp_path):
    from rosgraph_msgs.msg import Clock

    arrays = [Float64MultiArray(data=[0.25 * k, -1.0 / 3.0, 1e300]) for k in range(4)]
    clocks = [Clock() for _ in range(4)]
    for k, c in enumerate(clocks):
        c.clock.sec, c.clock.nanosec = k, 999_999_999 - k
    with BagWriter(tmp_path / "rec") as bag:
        bag.add_topic("/arr", "std_msgs/msg/Float64MultiArray")
        bag.add_topic(CLOCK_TOPIC, bags.CLOCK_TYPE)
        for k in range(4):
            bag.write_serialized("/arr", k, serialize_message(arrays[k]))
            bag.write_serialized(CLOCK_TOPIC, k, serialize_message(clocks[k]))
    got = _independent_read(tmp_path / "rec")
    assert [list(m.data) for _, m in got["/arr"]] == [list(m.data) for m in arrays]
    assert [(m.clock.sec, m.clock.nanosec) for _, m in got[CLOCK_TOPIC]] == [(k, 999_999_999 - k) for k in range(4)]


def test_msg_adapters_messages_recorded_serialized_read_back_as_a_gait(tmp_path):
    import msg_adapters as ma

    t, q, qd, e, _ = _gait(T=20)
    with BagWriter(tmp_path / "live") as bag:
        bag.add_topic(JOINT_STATES_TOPIC, bags.JOINT_STATES_TYPE)
        bag.add_topic(EXCITATION_TOPIC, bags.EXCITATION_TYPE)
        for k in range(len(t)):
            ns = bags.seconds_to_ns(t[k])
            bag.write_serialized(JOINT_STATES_TOPIC, ns, ma.to_cdr(ma.joint_state_to_msg(q[k], qd[k], t[k])))
            bag.write_serialized(EXCITATION_TOPIC, ns, ma.to_cdr(ma.labelled_array_to_msg(e[k], MUSCLE_NAMES)))
    rec = read_gait_bag(tmp_path / "live")
    assert np.array_equal(rec.q, q) and np.array_equal(rec.qd, qd) and np.array_equal(rec.excitation, e)


# ---------------------------------------------------------------------------------------------
# Writing safely
# ---------------------------------------------------------------------------------------------
def test_bag_appears_at_its_path_only_when_closed(tmp_path):
    bag = BagWriter(tmp_path / "late")
    bag.add_topic("/x", "std_msgs/msg/Float64")
    bag.write("/x", 0, T.Float64(data=1.0))
    assert not (tmp_path / "late").exists()
    bag.close()
    assert (tmp_path / "late" / "metadata.yaml").is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["late"]


def test_exception_inside_the_with_block_leaves_no_bag_and_no_temp_files(tmp_path):
    with pytest.raises(RuntimeError):
        with BagWriter(tmp_path / "broken") as bag:
            bag.add_topic("/x", "std_msgs/msg/Float64")
            bag.write("/x", 0, T.Float64(data=1.0))
            raise RuntimeError("simulated crash")
    assert list(tmp_path.iterdir()) == []


def test_existing_bag_is_kept_unless_overwrite_is_asked(tmp_path):
    t, q, qd, _, _ = _gait(T=4)
    write_gait_bag(tmp_path / "g", t, q, qd)
    with pytest.raises(BagError, match="already exists.*overwrite=True"):
        write_gait_bag(tmp_path / "g", t, q + 1, qd)
    write_gait_bag(tmp_path / "g", t, q + 1, qd, overwrite=True)
    assert np.array_equal(read_gait_bag(tmp_path / "g").q, q + 1)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g"]


def test_writing_to_an_unknown_topic_raises_bag_error_naming_add_topic(tmp_path):
    with BagWriter(tmp_path / "u") as bag:
        bag.add_topic("/x", "std_msgs/msg/Float64")
        with pytest.raises(BagError, match=r"'/y' was not added; call add_topic"):
            bag.write("/y", 0, T.Float64(data=1.0))
        with pytest.raises(BagError, match=r"'/y' was not added"):
            bag.write_serialized("/y", 0, b"\x00\x01\x00\x00" + bytes(8))


@pytest.mark.parametrize("timestamp", [-1, 1.5, "0", True])
def test_timestamps_must_be_non_negative_integer_nanoseconds(tmp_path, timestamp):
    with BagWriter(tmp_path / "ts") as bag:
        bag.add_topic("/x", "std_msgs/msg/Float64")
        with pytest.raises(BagError, match="non-negative integer of ns"):
            bag.write("/x", timestamp, T.Float64(data=1.0))


def test_bad_messages_types_and_serialized_bytes_are_rejected_with_bag_error(tmp_path):
    with BagWriter(tmp_path / "bad") as bag:
        bag.add_topic("/x", "std_msgs/msg/Float64")
        with pytest.raises(BagError, match="is not a std_msgs/msg/Float64"):
            bag.write("/x", 0, {"data": "not a number"})
        with pytest.raises(BagError, match="CDR encapsulation header"):
            bag.write_serialized("/x", 0, b"\x07")
        with pytest.raises(BagError, match="expected bytes"):
            bag.write_serialized("/x", 0, [0, 1, 0, 0])
        with pytest.raises(BagError, match="was added as std_msgs/msg/Float64"):
            bag.add_topic("/x", "std_msgs/msg/Int32MultiArray")
        with pytest.raises(BagError, match="pkg/msg/Type"):
            bag.add_topic("/z", "Float64")
        with pytest.raises(BagError, match="nosuch_msgs/msg/Thing is not a ROS 2 Jazzy type"):
            bag.add_topic("/z", "nosuch_msgs/msg/Thing")
        with pytest.raises(BagError, match="absolute ROS name"):
            bag.add_topic("relative", "std_msgs/msg/Float64")


def test_write_gait_bag_rejects_wrong_shapes_non_finite_values_and_bad_leg_states(tmp_path):
    t, q, qd, e, ls = _gait(T=5)
    with pytest.raises(BagError, match=r"q has shape \(5, 8\), expected \(5, 9\)"):
        write_gait_bag(tmp_path / "a", t, q[:, :8], qd)
    with pytest.raises(BagError, match="qd holds non-finite"):
        write_gait_bag(tmp_path / "a", t, q, np.where(qd > 0, np.nan, qd))
    with pytest.raises(BagError, match="leg_state holds values outside 0..4"):
        write_gait_bag(tmp_path / "a", t, q, qd, leg_state=ls + 5)
    with pytest.raises(BagError, match="not non-decreasing"):
        write_gait_bag(tmp_path / "a", t[::-1], q, qd)
    with pytest.raises(BagError, match="excitation has shape"):
        write_gait_bag(tmp_path / "a", t, q, qd, excitation=e[:, :3])
    assert list(tmp_path.iterdir()) == []


# ---------------------------------------------------------------------------------------------
# Reading damaged or missing bags
# ---------------------------------------------------------------------------------------------
def test_missing_directory_raises_bag_error_naming_the_path(tmp_path):
    with pytest.raises(BagError, match=rf"{tmp_path / 'nope'}: no such bag directory"):
        BagReader(tmp_path / "nope")


def test_directory_without_metadata_raises_bag_error_suggesting_reindex(gait_bag):
    path, _ = gait_bag
    (path / "metadata.yaml").unlink()
    with pytest.raises(BagError, match=r"has no metadata.yaml.*ros2 bag reindex"):
        BagReader(path)


def test_missing_mcap_file_raises_bag_error_naming_it(gait_bag):
    path, _ = gait_bag
    (mcap_file,) = path.glob("*.mcap")
    mcap_file.unlink()
    with pytest.raises(BagError, match=rf"lists {mcap_file.name} but the file is missing"):
        BagReader(path)


def test_garbled_metadata_raises_bag_error(gait_bag):
    path, _ = gait_bag
    (path / "metadata.yaml").write_text("just: [a, list")
    with pytest.raises(BagError, match="metadata.yaml: is not valid rosbag2 metadata"):
        BagReader(path)


def test_reading_an_unknown_topic_raises_bag_error_listing_the_topics(gait_bag):
    path, _ = gait_bag
    with pytest.raises(BagError, match=r"has no topic \['/nope'\]; its topics are"):
        list(BagReader(path).messages(["/nope"]))


def _truncated_bag(tmp_path, n=400, keep=0.5):
    """A bag of n messages of 8 kB (rosbags writes 1 MiB chunks: 3+ of them), its MCAP file cut to
    `keep` of its length."""
    layout = bags.labelled_layout([f"v{i}" for i in range(1000)])
    with BagWriter(tmp_path / "cut") as bag:
        bag.add_topic("/x", "std_msgs/msg/Float64MultiArray")
        for k in range(n):
            bag.write("/x", k, T.Float64MultiArray(layout=layout, data=np.full(1000, float(k))))
    (mcap_file,) = (tmp_path / "cut").glob("*.mcap")
    data = mcap_file.read_bytes()
    mcap_file.write_bytes(data[: int(len(data) * keep)])
    return tmp_path / "cut"


def test_truncated_mcap_raises_bag_error_saying_how_to_read_what_is_left(tmp_path):
    path = _truncated_bag(tmp_path)
    with pytest.raises(BagError, match=r"truncated.*allow_truncated=True.*complete messages before the cut"):
        list(BagReader(path).messages())


def test_truncated_mcap_with_allow_truncated_yields_the_complete_messages_before_the_cut(tmp_path):
    path = _truncated_bag(tmp_path)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        got = [(ts, float(m.data[0])) for _, ts, m in BagReader(path, allow_truncated=True).messages()]
    assert any(issubclass(w.category, BagTruncatedWarning) for w in caught)
    assert 0 < len(got) < 400
    assert got == [(k, float(k)) for k in range(len(got))]


def test_mcap_cut_inside_its_header_still_gives_bag_error_not_a_library_trace(tmp_path):
    path = _truncated_bag(tmp_path, keep=0.001)
    with pytest.raises(BagError, match="truncated"):
        list(BagReader(path).messages())
    with warnings.catch_warnings(record=True):
        warnings.simplefilter("always")
        assert list(BagReader(path, allow_truncated=True).messages()) == []


def _with_crcs(path, chunk_size=64 * 1024):
    """Rewrite bag `path`'s MCAP file with the mcap library's writer, which stores each chunk's
    CRC as `ros2 bag record` does (rosbags' writer stores none), uncompressed so a flipped byte
    still parses; the metadata stays valid. Returns the file and its chunk indexes."""
    import io

    from mcap.writer import CompressionType, Writer

    (mcap_file,) = path.glob("*.mcap")
    with open(mcap_file, "rb") as stream:
        reader = make_reader(stream)
        header, summary = reader.get_header(), reader.get_summary()
        records = list(reader.iter_messages(log_time_order=True))
    out = io.BytesIO()
    writer = Writer(out, chunk_size=chunk_size, compression=CompressionType.NONE)
    writer.start(profile=header.profile, library=header.library)
    schemas = {i: writer.register_schema(x.name, x.encoding, x.data) for i, x in summary.schemas.items()}
    channels = {i: writer.register_channel(c.topic, c.message_encoding, schemas[c.schema_id], c.metadata)
                for i, c in summary.channels.items()}
    for _schema, channel, message in records:
        writer.add_message(channels[channel.id], message.log_time, message.data, message.publish_time, message.sequence)
    writer.finish()
    mcap_file.write_bytes(out.getvalue())
    with open(mcap_file, "rb") as stream:
        return mcap_file, make_reader(stream).get_summary().chunk_indexes


def _flip_inside_chunk(mcap_file, chunk) -> None:
    """Change one byte of message data in the middle of `chunk`: it still parses, its CRC no longer matches."""
    data = bytearray(mcap_file.read_bytes())
    data[chunk.chunk_start_offset + chunk.chunk_length // 2] ^= 0x01
    mcap_file.write_bytes(bytes(data))


def test_a_bad_crc_is_named_as_such_not_as_truncation_or_any_damage(tmp_path):
    path = _truncated_bag(tmp_path, n=100, keep=1.0)
    mcap_file, chunks = _with_crcs(path)
    assert len(chunks) > 3 and [m for _, _, m in BagReader(path).messages()][-1].data[0] == 99.0  # valid as written
    _flip_inside_chunk(mcap_file, chunks[2])
    with pytest.raises(BagError, match=r"cut: bad CRC: a chunk of its MCAP file does not match the checksum") as err:
        list(BagReader(path).messages())
    assert "truncated" not in str(err.value)


def test_a_bad_crc_before_the_cut_of_a_truncated_file_is_not_taken_for_the_cut(tmp_path):
    """Reading a truncated file's complete messages stops at the cut only: a chunk with a bad CRC
    before it raises BagError naming the CRC, rather than dropping its messages and every later one
    silently and calling the file truncated."""
    path = _truncated_bag(tmp_path, n=100, keep=1.0)
    mcap_file, chunks = _with_crcs(path)
    data = mcap_file.read_bytes()
    cut = chunks[-1].chunk_start_offset + chunks[-1].chunk_length // 2
    mcap_file.write_bytes(data[:cut])  # cut inside the last chunk
    with warnings.catch_warnings(record=True):
        warnings.simplefilter("always")
        got = [float(m.data[0]) for _, _, m in BagReader(path, allow_truncated=True).messages()]
    assert got == [float(k) for k in range(len(got))] and 90 < len(got) < 100  # CRC-checked, the cut alone ends it
    _flip_inside_chunk(mcap_file, chunks[1])
    with pytest.raises(BagError, match=r"bad CRC before the cut, near byte \d+ of \d+ \(crc validation failed"):
        list(BagReader(path, allow_truncated=True).messages())


def test_trailing_bytes_are_dropped_only_when_they_are_alignment_padding(tmp_path):
    from std_msgs.msg import Float64, String

    with BagWriter(tmp_path / "pad") as bag:
        bag.add_topic("/js", bags.JOINT_STATES_TYPE)
        bag.add_topic("/s", "std_msgs/msg/String")
        bag.add_topic("/f", "std_msgs/msg/Float64")
        js = serialize_message(JointState(name=["a"], position=[1.0], velocity=[2.0]))  # padded by Fast CDR
        bag.write_serialized("/js", 0, js)
        bag.write_serialized("/s", 1, serialize_message(String(data="ab")) + b"\x00")  # 7 body bytes + 1: aligned to 8
        bag.write_serialized("/f", 2, serialize_message(Float64(data=0.5)))
    assert len(js) > len(bags.TYPESTORE.serialize_cdr(bags.TYPESTORE.deserialize_cdr(js[:-4], bags.JOINT_STATES_TYPE),
                                                      bags.JOINT_STATES_TYPE))  # the case is real: padding exists
    msgs = {topic: m for topic, _, m in BagReader(tmp_path / "pad").messages()}
    assert list(msgs["/js"].position) == [1.0] and msgs["/s"].data == "ab" and msgs["/f"].data == 0.5
    for topic, extra, why in (("/f", b"\x00\x00\x00\x00", r"of 8 body bytes; alignment padding there would be none"),
                              ("/s", b"\x00\x00", r"the last 2 \(0000\) .* would be \[1\] byte")):
        msg = Float64(data=0.5) if topic == "/f" else String(data="ab")
        with BagWriter(tmp_path / "bad", overwrite=True) as bag:
            bag.add_topic(topic, "std_msgs/msg/Float64" if topic == "/f" else "std_msgs/msg/String")
            bag.write_serialized(topic, 5, serialize_message(msg) + extra)
        with pytest.raises(BagError, match=rf"message on {topic} at 5 ns: bad padding: .*{why}"):
            list(BagReader(tmp_path / "bad").messages())


# ---------------------------------------------------------------------------------------------
# The ROS-free core
# ---------------------------------------------------------------------------------------------
ROS_PYTHON = ("rclpy", "rosidl_runtime_py", "std_msgs", "sensor_msgs", "builtin_interfaces", "rosgraph_msgs",
              "diagnostic_msgs")


@pytest.mark.parametrize("module", ["exo_gait.bags", "msg_adapters.names"])
def test_importing_exo_gait_bags_or_the_topic_names_does_not_import_rclpy(module):
    code = f"import sys, {module}; print(sorted({{m.split('.')[0] for m in sys.modules}} & {set(ROS_PYTHON)!r}))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_msg_adapters_owns_the_topic_names_that_bags_and_the_adapters_use():
    import msg_adapters
    from msg_adapters import names, topics

    for name in ("JOINT_STATES_TOPIC", "COMMAND_TYPE", "TOPIC_TYPES", "LEG_STATE_NAMES", "encode_labels"):
        assert getattr(bags, name) is getattr(names, name), name
    assert msg_adapters.TOPIC_TYPES is topics.TOPIC_TYPES is names.TOPIC_TYPES
    with pytest.raises(BagError, match="is not of the form"):  # the bag API keeps its error type
        bags.normalize_msgtype("sensor_msgs/JointState/extra")


def test_labels_with_separator_or_duplicates_are_rejected():
    assert bags.decode_labels(bags.encode_labels(MUSCLE_NAMES)) == MUSCLE_NAMES
    with pytest.raises(ValueError, match="without surrounding spaces"):
        bags.encode_labels(["a,b"])
    with pytest.raises(ValueError, match="labels repeat"):
        bags.encode_labels(["a", "a"])


def test_seconds_to_ns_rounds_to_the_nearest_nanosecond_even_for_large_times():
    assert bags.seconds_to_ns(1.5) == 1_500_000_000
    assert bags.seconds_to_ns(0.005 * 3) == 15_000_000
    assert bags.seconds_to_ns(1_700_000_000.25) == 1_700_000_000_250_000_000
    with pytest.raises(ValueError, match="non-negative"):
        bags.seconds_to_ns(-1.0)


def test_read_labelled_arrays_rejects_unlabelled_messages(tmp_path):
    with BagWriter(tmp_path / "nolabel") as bag:
        bag.add_topic(EXCITATION_TOPIC, bags.EXCITATION_TYPE)
        msg = Float64MultiArray(data=[0.0] * 14)
        msg.layout.dim = [MultiArrayDimension(label="", size=14, stride=14), MultiArrayDimension()]
        bag.write_serialized(EXCITATION_TOPIC, 0, serialize_message(msg))
    with pytest.raises(BagError, match="2 layout dimensions"):
        bags.read_labelled_arrays(tmp_path / "nolabel", EXCITATION_TOPIC, MUSCLE_NAMES)
