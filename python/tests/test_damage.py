"""Damage and live logs as the C++ tools treat them: every sound block
before a damaged one is readable, a range that reaches the damage raises
with the byte offset and the last good step, a finished run's stream must
reach its final step, a crafted block cannot make the reader allocate
beyond the file, and a log being written says so."""
import os
import resource
import shutil
import signal
import struct
import subprocess
import time
import zlib

import numpy as np
import pytest

import grainlog
from grainlog.stream import BLOCK_HEADER, Cursor, Stream
from conftest import SHORT


def blocks(log_dir):
    return list(Stream(os.path.join(log_dir, "stream.glog")).blocks(decode=False))


def rewrite_block(path, offset, payload, raw_size=None, encoding=0):
    """Replaces the block at `offset` with `payload`, its header's sizes and
    checksums made to match (so that only the content is wrong)."""
    data = bytearray(open(path, "rb").read())
    fields = list(BLOCK_HEADER.unpack_from(data, offset))
    old_end = offset + BLOCK_HEADER.size + fields[5]
    fields[4], fields[5], fields[6] = encoding, len(payload), len(payload) if raw_size is None else raw_size
    fields[7] = zlib.crc32(payload)
    header = bytearray(BLOCK_HEADER.pack(*fields))
    header[-4:] = struct.pack("<I", zlib.crc32(bytes(header[:-4])))
    open(path, "wb").write(bytes(data[:offset] + header + payload + data[old_end:]))


def varint(n):
    out = bytearray()
    while True:
        byte, n = n & 0x7F, n >> 7
        out.append(byte | (0x80 if n else 0))
        if not n:
            return bytes(out)


def test_a_range_before_the_damage_is_read_and_one_that_reaches_it_raises(log_dir, copy_of):
    damaged = copy_of(log_dir)
    stream = os.path.join(damaged, "stream.glog")
    all_blocks = blocks(damaged)
    assert len(all_blocks) >= 3
    target = all_blocks[len(all_blocks) // 2]
    data = bytearray(open(stream, "rb").read())
    data[target.offset + BLOCK_HEADER.size + 5] ^= 0xFF  # inside its payload
    open(stream, "wb").write(bytes(data))
    good = grainlog.open_log(log_dir).events()
    before = all_blocks[len(all_blocks) // 2 - 1].last_step
    log = grainlog.open_log(damaged)
    part = log.events(to_step=before)
    np.testing.assert_array_equal(part["step"], good["step"][good["step"] <= before])
    with pytest.raises(grainlog.FormatError) as error:
        log.events()
    assert error.value.offset == target.offset
    assert error.value.last_good_step == before
    assert "block at byte %d: block payload fails its checksum" % target.offset in str(error.value)
    assert str(before) in str(error.value)
    end = log.stream_end  # the truth after any read
    assert (end.state, end.offset, end.last_step) == ("damaged", target.offset, before)
    with pytest.raises(grainlog.FormatError):
        log.macro()


def test_a_finished_runs_stream_must_reach_its_final_step(log_dir, copy_of):
    cut = copy_of(log_dir)
    stream = os.path.join(cut, "stream.glog")
    last = blocks(cut)[-1]
    with open(stream, "r+b") as f:
        f.truncate(last.offset)  # exactly at a block boundary
    log = grainlog.open_log(cut)
    assert log.stream_end.state == "damaged"
    with pytest.raises(grainlog.FormatError, match="short of the finished run's final step"):
        log.events()
    # The same stream in a run still being written (no result.ini) ends quietly.
    os.remove(os.path.join(cut, "result.ini"))
    live = grainlog.open_log(cut)
    assert live.stream_end.state == "complete"
    assert len(live.events()["step"]) < len(grainlog.open_log(log_dir).events()["step"])
    with open(stream, "r+b") as f:
        f.truncate(last.offset - 7)  # mid-block: a block being written
    assert grainlog.open_log(cut).stream_end.state == "truncated"
    assert len(grainlog.open_log(cut).events()["step"]) > 0


def test_a_block_length_past_the_end_of_a_finished_run_is_damage(log_dir, copy_of):
    bogus = copy_of(log_dir)
    stream = os.path.join(bogus, "stream.glog")
    last = blocks(bogus)[-1]
    data = bytearray(open(stream, "rb").read())
    fields = list(BLOCK_HEADER.unpack_from(data, last.offset))
    fields[5] = 500_000_000  # stored bytes, with a valid header checksum
    header = bytearray(BLOCK_HEADER.pack(*fields))
    header[-4:] = struct.pack("<I", zlib.crc32(bytes(header[:-4])))
    data[last.offset:last.offset + BLOCK_HEADER.size] = header
    open(stream, "wb").write(bytes(data))
    with pytest.raises(grainlog.FormatError, match="short of the finished run's final step"):
        grainlog.open_log(bogus).events()


def test_a_block_of_another_run_is_refused(log_dir, copy_of):
    log = grainlog.open_log(log_dir)
    assert len(log.run_id) == 16
    assert log.snapshots[0].read()["run_id"] == log.run_id
    foreign = copy_of(log_dir, "foreign")
    stream = os.path.join(foreign, "stream.glog")
    second = blocks(foreign)[1]
    data = bytearray(open(stream, "rb").read())
    fields = list(BLOCK_HEADER.unpack_from(data, second.offset))
    fields[10] ^= 1 << 40  # the run id's high half, with a valid header checksum: a block another run wrote
    header = bytearray(BLOCK_HEADER.pack(*fields))
    header[-4:] = struct.pack("<I", zlib.crc32(bytes(header[:-4])))
    data[second.offset:second.offset + BLOCK_HEADER.size] = header
    open(stream, "wb").write(bytes(data))
    with pytest.raises(grainlog.FormatError, match="block at byte %d: of another run" % second.offset) as caught:
        grainlog.open_log(foreign).events()
    assert caught.value.offset == second.offset


def test_a_stream_of_format_one_still_reads(log_dir, copy_of):
    """Format 1's 48-byte blocks carry the run id's low 32 bits."""
    older = copy_of(log_dir, "format1")
    stream = os.path.join(older, "stream.glog")
    data = open(stream, "rb").read()
    run_id = grainlog.open_log(log_dir).run_id
    out = bytearray()
    for b in blocks(older):
        fields = list(BLOCK_HEADER.unpack_from(data, b.offset))
        fields[1], fields[2], fields[10] = 1, 1, int(run_id, 16) & 0xFFFFFFFF
        header = bytearray(grainlog.stream.BLOCK_HEADERS[1].pack(*fields))
        header[-4:] = struct.pack("<I", zlib.crc32(bytes(header[:-4])))
        out += header + data[b.offset + BLOCK_HEADER.size:b.offset + BLOCK_HEADER.size + fields[5]]
    open(stream, "wb").write(bytes(out))
    assert len(out) == len(data) - 4 * len(blocks(log_dir))
    np.testing.assert_array_equal(grainlog.open_log(older).events()["step"], grainlog.open_log(log_dir).events()["step"])
    assert grainlog.open_log(older).stream_end.state == "complete"


def test_a_snapshot_of_another_run_is_refused(log_dir, moving_log_dir, copy_of):
    """Another run's snapshot copied into a log, even of the same grains
    under the same name, is refused when read, naming the file."""
    foreign = copy_of(log_dir, "foreign_snapshot")
    ours = grainlog.open_log(foreign)
    theirs = grainlog.open_log(moving_log_dir)
    assert ours.run_id != theirs.run_id
    step = theirs.snapshots[1].step
    target = os.path.join(foreign, "snapshots", os.path.basename(theirs.snapshots[1].path))
    shutil.copyfile(theirs.snapshots[1].path, target)
    log = grainlog.open_log(foreign)
    with pytest.raises(grainlog.FormatError, match="of run %s, not of .*header.h5's run %s: the snapshot or the "
                                                   "header is another run's" % (theirs.run_id, ours.run_id)) as caught:
        log.snapshots.at_step(step).read()
    assert caught.value.path == target
    assert log.snapshots[0].read()["run_id"] == ours.run_id, "the log's own snapshots still read"


def test_crafted_sizes_and_counts_are_refused_within_the_files_memory(log_dir, copy_of):
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # kB
    bomb = copy_of(log_dir, "bomb")
    first = Stream(os.path.join(bomb, "stream.glog")).blocks().__next__()
    # A payload that claims to decompress to 1 GiB.
    rewrite_block(os.path.join(bomb, "stream.glog"), first.offset, zlib.compress(first.payload), raw_size=1 << 30,
                  encoding=1)
    with pytest.raises(grainlog.FormatError, match="does not decompress to its"):
        grainlog.open_log(bomb).events()
    # An events section that claims 2^40 events.
    counted = copy_of(log_dir, "counted")
    r = Cursor(first.payload, "test")
    events_section, macro_rest = r.section(), first.payload[r.at:]
    c = Cursor(events_section, "test")
    c.take(9)  # mu and the force bits
    c.varint()  # the count
    forged = events_section[:9] + varint(1 << 40) + events_section[c.at:]
    payload = varint(len(forged)) + varint(0) + forged + macro_rest
    rewrite_block(os.path.join(counted, "stream.glog"), first.offset, payload)
    with pytest.raises(grainlog.FormatError, match="cannot fit"):
        grainlog.open_log(counted).events()
    grown_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024
    assert grown_mb < 200, "the reader took %.0f MB for crafted blocks" % grown_mb


def test_a_log_being_written_says_so(sim, tmp_path):
    run_dir = str(tmp_path / "live")
    slow = [a for a in SHORT if not a.startswith("--grains.count")] + ["--grains.count=400", "--biaxial.dsigma1=1e-7"]
    engine = subprocess.Popen([sim, *slow, "--output.dir=" + run_dir], stdout=subprocess.DEVNULL,
                              stderr=subprocess.PIPE, text=True)
    try:
        header = os.path.join(run_dir, "header.h5")
        deadline = time.monotonic() + 120  # a bound on the wait, not a timing assertion
        while not os.path.exists(header) and engine.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert os.path.exists(header), "the engine published no header.h5 (exit %s)" % engine.poll()
        log = grainlog.open_log(run_dir)
        assert log.is_being_written
        assert log.outcome is None
        log.events()  # a live log reads without error
    finally:
        engine.send_signal(signal.SIGKILL)
        engine.wait(timeout=60)
    assert not grainlog.open_log(run_dir).is_being_written


def test_a_header_whose_config_was_edited_is_refused(log_dir, copy_of):
    """The header's id is recomputed from its config and grains, as the C++
    readers do (FORMAT.md, "Run id"): an edited setting with the id kept is
    refused, naming both ids; the log's own header reads."""
    import h5py
    from grainlog.run_id import crc64_xz
    assert crc64_xz([b"123456789"]) == 0x995DC9BBDF1939FA  # CRC-64/XZ's check value
    edited = copy_of(log_dir, "edited")
    with h5py.File(os.path.join(edited, "header.h5"), "r+") as f:
        config = f.attrs["config"]
        config = config.decode() if isinstance(config, bytes) else config
        assert "dsigma1 = 2e-05" in config
        f.attrs["config"] = config.replace("dsigma1 = 2e-05", "dsigma1 = 1e-05")
    run_id = grainlog.open_log(log_dir).run_id
    with pytest.raises(grainlog.FormatError, match="its run id %s is not the id of the config and grains it holds"
                                                   % run_id):
        grainlog.open_log(edited)
    unread = copy_of(log_dir, "unread")  # a key the run does not read is no part of its id
    with h5py.File(os.path.join(unread, "header.h5"), "r+") as f:
        config = f.attrs["config"]
        config = config.decode() if isinstance(config, bytes) else config
        f.attrs["config"] = config.replace("[run]\n", "[run]\n# a comment\n").replace("threads = 1", "threads = 7")
    assert grainlog.open_log(unread).run_id == run_id
