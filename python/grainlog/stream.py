"""stream.glog, decoded from its specification (log_format/FORMAT.md): a
sequence of blocks, each a header (52 bytes in stream format 2, with the
whole run id as its tag; 48 in format 1, with the id's low 32 bits) and a
checksummed payload.

Every header and payload checksum is verified. What the reader allocates is
bounded by the file: a block whose stored length runs past the end of the
file, or whose payload would decompress beyond its header's raw size, is
never read into memory beyond those sizes.
"""
import struct
import zlib
from typing import Iterator, NamedTuple, Optional

from .errors import FormatError

BLOCK_LEAD = struct.Struct("<4sHH")  # magic, major, minor: the header's size follows from the major
BLOCK_HEADERS = {1: struct.Struct("<4sHHHHIIIqqII"),  # 48 bytes: a 32-bit tag
                 2: struct.Struct("<4sHHHHIIIqqQI")}  # 52 bytes: the whole run id
BLOCK_HEADER = BLOCK_HEADERS[2]  # the format this reader's engine writes
MAGIC = b"GLBK"
READABLE_MAJOR = 2
MAX_PAYLOAD = 1 << 30  # the C++ reader's bound on a block's stored and raw sizes
INTERVAL = 1  # record type: slip events and macro samples
ZLIB = 1


class Block(NamedTuple):
    """A sound block: its record type, the steps it covers and its decoded payload."""
    kind: int
    first_step: int
    last_step: int
    payload: bytes
    offset: int
    where: str


class StreamEnd(NamedTuple):
    """Where a stream's blocks end.

    state : "complete" (the last block ends at the file's end), "truncated"
        (the file ends inside a block: a log being written, or cut) or
        "damaged" (a block fails its checks);
    offset : the byte where the readable blocks end;
    last_step : the last step of the last sound block (None if none);
    reason : for "damaged", what failed.
    """
    state: str
    offset: int
    last_step: Optional[int]
    reason: str = ""


class _Damage(Exception):
    def __init__(self, offset: int, reason: str):
        super().__init__(reason)
        self.offset, self.reason = offset, reason


def _inflate(body: bytes, size: int, where: str) -> bytes:
    """zlib data that must decompress to exactly `size` bytes, never more in memory."""
    inflater = zlib.decompressobj()
    try:
        raw = inflater.decompress(body, size + 1)
    except zlib.error as e:
        raise FormatError("%s: does not decompress (%s)" % (where, e)) from None
    if len(raw) != size or inflater.unconsumed_tail:
        raise FormatError("%s: does not decompress to its %d bytes" % (where, size))
    return raw


class Cursor:
    """A cursor over a payload, with the stream's varints and sections."""

    def __init__(self, data: bytes, where: str):
        self.data, self.at, self.where = data, 0, where

    def remaining(self) -> int:
        return len(self.data) - self.at

    def take(self, n: int) -> bytes:
        if n < 0 or self.at + n > len(self.data):
            raise FormatError("%s: payload ends early" % self.where)
        chunk = self.data[self.at:self.at + n]
        self.at += n
        return chunk

    def varint(self) -> int:
        value, shift = 0, 0
        while True:
            byte = self.take(1)[0]
            value |= (byte & 0x7F) << shift
            if byte < 0x80:
                return value
            shift += 7
            if shift > 63:
                raise FormatError("%s: varint too long" % self.where)

    def signed(self) -> int:
        z = self.varint()
        return (z >> 1) ^ -(z & 1)

    def count(self, bytes_each: int, what: str) -> int:
        """A count of items that take at least `bytes_each` bytes each: more
        than the payload can hold is damage, not a reason to allocate."""
        n = self.varint()
        if n * bytes_each > self.remaining():
            raise FormatError("%s: %d %s cannot fit in the %d bytes left" % (self.where, n, what, self.remaining()))
        return n

    def section(self) -> bytes:
        raw_size, packed_size = self.varint(), self.varint()
        body = self.take(raw_size if packed_size == 0 else packed_size)
        if packed_size == 0:
            return body
        if raw_size > MAX_PAYLOAD:
            raise FormatError("%s: a section of %d bytes" % (self.where, raw_size))
        return _inflate(body, raw_size, self.where + " section")


def stream_tag(run_id: Optional[str], major: int = READABLE_MAJOR) -> int:
    """The tag of a run id that each block of a stream of format `major`
    carries: the whole id in format 2, its low 32 bits in format 1 (never 0;
    0: a log from before run ids)."""
    if not run_id:
        return 0
    tag = int(run_id, 16) if major >= 2 else int(run_id, 16) & 0xFFFFFFFF
    return tag if tag else 1


class Stream:
    """The blocks of one stream.glog file; with `run_id`, every block must
    carry its tag (stream_tag of the header's run id in the block's format),
    or the stream is another run's."""

    def __init__(self, path: str, run_id: Optional[str] = None, check_tags: bool = False):
        self.path = path
        self.run_id, self.check_tags = run_id, check_tags

    def _read(self) -> bytes:
        """The file's bytes; none where the engine has not created it yet (a
        finished run without its stream is damage: RunLog judges it)."""
        try:
            with open(self.path, "rb") as f:
                return f.read()
        except FileNotFoundError:
            return b""

    def blocks(self, from_step: Optional[int] = None, to_step: Optional[int] = None,
               decode: bool = True) -> Iterator[Block]:
        """The sound blocks in order that reach `from_step`, up to the first
        whose first step is past `to_step` (the blocks before `from_step` are
        checked, not decompressed); a damaged block raises FormatError
        (offset, last good step). After the iteration ends, `self.end` says
        where and why."""
        data = self._read()
        offset, last_step, previous = 0, None, None
        self.end = None
        try:
            while offset < len(data):
                if offset + BLOCK_LEAD.size > len(data):
                    self.end = StreamEnd("truncated", offset, last_step)
                    return
                magic, major, _ = BLOCK_LEAD.unpack_from(data, offset)
                where = "%s: block at byte %d" % (self.path, offset)
                if magic != MAGIC or major == 0:
                    raise _Damage(offset, "block header fails its checksum (damaged data)")
                if major > READABLE_MAJOR:
                    raise FormatError("%s: stream format %d is newer than this reader (or its block header is "
                                      "damaged)" % (where, major), self.path, offset)
                header = BLOCK_HEADERS[major]
                if offset + header.size > len(data):
                    self.end = StreamEnd("truncated", offset, last_step)
                    return
                fields = header.unpack_from(data, offset)
                _, _, _, kind, encoding, stored, raw, crc, first, last, tag, header_crc = fields
                if zlib.crc32(data[offset:offset + header.size - 4]) != header_crc:
                    raise _Damage(offset, "block header fails its checksum (damaged data)")
                expected = stream_tag(self.run_id, major)
                if self.check_tags and tag != expected:
                    digits = 16 if major >= 2 else 8
                    raise _Damage(offset, "of another run than the header (stream tag %0*x, the header's %0*x): "
                                          "the header or the stream is another run's" %
                                  (digits, tag, digits, expected))
                if stored > MAX_PAYLOAD or raw > MAX_PAYLOAD or encoding not in (0, ZLIB):
                    raise _Damage(offset, "impossible sizes or encoding in a header that passes its checksum")
                start = offset + header.size
                if start + stored > len(data):
                    self.end = StreamEnd("truncated", offset, last_step)
                    return
                if previous is not None and (first < previous[0] or last < previous[1]):
                    raise _Damage(offset, "steps %d..%d go back behind the previous block's" % (first, last))
                if to_step is not None and first > to_step:
                    self.end = None  # stopped before the end: where it ends is not known from this read
                    return
                payload = data[start:start + stored]
                if zlib.crc32(payload) != crc:
                    raise _Damage(offset, "block payload fails its checksum (damaged data)")
                wanted = from_step is None or last >= from_step
                if decode and wanted:
                    if encoding == ZLIB:
                        payload = _inflate(payload, raw, where)
                    elif len(payload) != raw:
                        raise _Damage(offset, "payload size")
                previous = (first, last)
                if wanted:
                    yield Block(kind, first, last, payload, offset, where)
                last_step, offset = last, start + stored
            self.end = StreamEnd("complete", offset, last_step)
        except _Damage as d:
            self.end = StreamEnd("damaged", d.offset, last_step, d.reason)
            raise FormatError("%s: block at byte %d: %s (the last sound block ends at step %s)" %
                              (self.path, d.offset, d.reason, last_step), self.path, d.offset, last_step) from None

    def scan(self) -> StreamEnd:
        """Where the stream ends, from a pass over every block's checksums
        (no decompression)."""
        try:
            for _ in self.blocks(decode=False):
                pass
        except FormatError:
            pass
        return self.end
