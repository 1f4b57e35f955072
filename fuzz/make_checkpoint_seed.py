#!/usr/bin/env python3
"""A fuzzing seed from a real checkpoint (io/checkpoint.hpp): the same header and blocks, each
block longer than KEEP values cut to its first CUT values (the flow's particles and fields, the
frozen wake's slabs), so that the seed stays ~100 kB while every block name and the small
objects' value lists are those of a real run.
Usage: make_checkpoint_seed.py CHECKPOINT.bin SEED.bin [KEEP]"""
import struct
import sys
import zlib

KEEP, CUT = 12000, 8

src, dst = sys.argv[1], sys.argv[2]
if len(sys.argv) > 3:
    KEEP = int(sys.argv[3])
b = open(src, "rb").read()
assert b[:8] == b"FLAPSIMC", "not a checkpoint"
fmt, = struct.unpack_from("<I", b, 8)
pos = 20
n, = struct.unpack_from("<I", b, pos)
program = b[pos + 4:pos + 4 + n]
pos += 4 + n
hash_, blocks = struct.unpack_from("<QQ", b, pos)
pos += 16
out = []
for _ in range(blocks):
    n, = struct.unpack_from("<I", b, pos)
    name = b[pos + 4:pos + 4 + n]
    pos += 4 + n
    typ, count = struct.unpack_from("<BQ", b, pos)
    pos += 9
    size = 1 if typ == 3 else 8
    data = b[pos:pos + count * size]
    pos += count * size
    if count > KEEP:
        count, data = CUT, data[:CUT * size]
    out.append(struct.pack("<I", len(name)) + name + struct.pack("<BQ", typ, count) + data)
body = struct.pack("<I", len(program)) + program + struct.pack("<QQ", hash_, blocks) + b"".join(out)
total = 8 + 4 + 8 + len(body) + 4
head = b"FLAPSIMC" + struct.pack("<IQ", fmt, total)
whole = head + body
open(dst, "wb").write(whole + struct.pack("<I", zlib.crc32(whole)))
print(dst, total, "bytes")
