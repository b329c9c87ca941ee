#!/usr/bin/env python3
"""Writes small PNGs of every colour type and bit depth (some interlaced, with tRNS, all
five row filters) into a folder: seeds for the png_decode fuzz target, which otherwise
starts only from the 8-bit RGBA golden baselines. Usage: fuzz/png_seeds.py OUT_DIR"""
import os
import struct
import sys
import zlib

W, H = 5, 3  # odd sizes, so every Adam7 pass has a partial row or column
ADAM7 = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]
CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}  # grey, RGB, palette, grey+alpha, RGBA


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def sample(x, y, c, depth):
    return (x * 7 + y * 13 + c * 29) % (1 << depth)


def pack_row(pixels, depth):
    if depth >= 8:
        return b"".join(v.to_bytes(depth // 8, "big") for px in pixels for v in px)
    bits, out, n = 0, bytearray(), 0
    for px in pixels:
        for v in px:
            bits = (bits << depth) | v
            n += depth
            if n == 8:
                out.append(bits)
                bits, n = 0, 0
    if n:
        out.append(bits << (8 - n))
    return bytes(out)


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def filter_rows(rows, bpp):
    out, prev = bytearray(), bytes(len(rows[0])) if rows else b""
    for i, row in enumerate(rows):
        kind = i % 5
        f = bytearray()
        for j, v in enumerate(row):
            a = row[j - bpp] if j >= bpp else 0
            b = prev[j]
            c = prev[j - bpp] if j >= bpp else 0
            pred = [0, a, b, (a + b) // 2, paeth(a, b, c)][kind]
            f.append((v - pred) & 0xFF)
        out += bytes([kind]) + f
        prev = row
    return bytes(out)


def png(ctype, depth, interlace=False, trns=False):
    ch = CHANNELS[ctype]
    bpp = max(1, ch * depth // 8)
    raw = b""
    passes = ADAM7 if interlace else [(0, 0, 1, 1)]
    for x0, y0, dx, dy in passes:
        xs, ys = range(x0, W, dx), range(y0, H, dy)
        if not xs or not ys:
            continue
        rows = [pack_row([[sample(x, y, c, depth) for c in range(ch)] for x in xs], depth) for y in ys]
        raw += filter_rows(rows, bpp)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, depth, ctype, 0, 0, int(interlace)))
    if ctype == 3:
        n = 1 << depth
        out += chunk(b"PLTE", bytes((i * 37 + k * 91) % 256 for i in range(n) for k in range(3)))
        if trns:
            out += chunk(b"tRNS", bytes((i * 53) % 256 for i in range(n)))
    elif trns and ctype == 0:
        out += chunk(b"tRNS", struct.pack(">H", 1))
    elif trns and ctype == 2:
        out += chunk(b"tRNS", struct.pack(">HHH", 1, 2, 3))
    return out + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def main():
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    cases = [(0, d) for d in (1, 2, 4, 8, 16)] + [(2, 8), (2, 16), (3, 1), (3, 2), (3, 4), (3, 8), (4, 8), (4, 16),
                                                   (6, 8), (6, 16)]
    for ctype, depth in cases:
        variants = [(False, False), (True, False)]
        if ctype in (0, 2, 3):
            variants.append((False, True))
        for interlace, trns in variants:
            name = f"type{ctype}-{depth}bit{'-adam7' if interlace else ''}{'-trns' if trns else ''}.png"
            with open(os.path.join(out_dir, name), "wb") as f:
                f.write(png(ctype, depth, interlace, trns))


if __name__ == "__main__":
    main()
