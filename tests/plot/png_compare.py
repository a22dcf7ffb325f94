#!/usr/bin/env python3
"""Compares two PNG files pixel by pixel, tolerant to antialiasing, strict about moved lines.

    png_compare.py ACTUAL.png REFERENCE.png [--max-bad-share 0.0005] [--threshold 48]

A pixel of one image is *bad* when no pixel of the other image within one pixel of it (its
3x3 neighbourhood) matches it within `threshold` on every channel (0-255). A one-pixel
antialiasing shift therefore costs nothing, while a curve that moves by two pixels or more
leaves a trail of bad pixels along its whole length. The images must have the same size; the
comparison fails when bad pixels exceed `max-bad-share` of all pixels in either direction.
Exit 0 when they match, 1 when they differ, 2 on a bad file. Only zlib from the standard
library is used to decode (8-bit greyscale, RGB, RGBA, greyscale+alpha; no interlacing).
"""
import argparse
import struct
import sys
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, header = 8, [], None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if header is None:
        raise ValueError(f"{path}: no IHDR chunk")
    width, height, depth, colour, _, _, interlace = header
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace != 0:
        raise ValueError(f"{path}: only 8-bit non-interlaced grey/RGB/RGBA PNGs are supported")
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            elif kind != 0:
                raise ValueError(f"{path}: bad filter type {kind}")
        rows.append(line)
        previous = line
    # As RGB over white, so an alpha channel compares as what a viewer shows.
    pixels = []
    for line in rows:
        out = []
        for x in range(width):
            px = line[x * channels:(x + 1) * channels]
            if channels in (1, 2):
                rgb, alpha = (px[0],) * 3, (px[1] if channels == 2 else 255)
            else:
                rgb, alpha = tuple(px[:3]), (px[3] if channels == 4 else 255)
            out.append(tuple((v * alpha + 255 * (255 - alpha)) // 255 for v in rgb))
        pixels.append(out)
    return width, height, pixels


def bad_pixels(a, b, width, height, threshold):
    def close(p, q):
        return abs(p[0] - q[0]) <= threshold and abs(p[1] - q[1]) <= threshold and abs(p[2] - q[2]) <= threshold

    bad = 0
    for y in range(height):
        row_a, row_b = a[y], b[y]
        for x in range(width):
            p = row_a[x]
            if close(p, row_b[x]):
                continue
            found = False
            for yy in range(max(0, y - 1), min(height, y + 2)):
                for xx in range(max(0, x - 1), min(width, x + 2)):
                    if close(p, b[yy][xx]):
                        found = True
                        break
                if found:
                    break
            bad += 0 if found else 1
    return bad


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("actual")
    parser.add_argument("reference")
    parser.add_argument("--max-bad-share", type=float, default=0.0005)
    parser.add_argument("--threshold", type=int, default=48)
    args = parser.parse_args()
    try:
        wa, ha, a = read_png(args.actual)
        wb, hb, b = read_png(args.reference)
    except (OSError, ValueError, zlib.error) as error:
        print(f"png_compare: {error}", file=sys.stderr)
        return 2
    if (wa, ha) != (wb, hb):
        print(f"png_compare: {args.actual} is {wa}x{ha}, {args.reference} is {wb}x{hb}")
        return 1
    total = wa * ha
    bad = max(bad_pixels(a, b, wa, ha, args.threshold), bad_pixels(b, a, wa, ha, args.threshold))
    limit = args.max_bad_share * total
    verdict = "match" if bad <= limit else "DIFFER"
    print(f"png_compare: {verdict}: {bad} bad pixels of {total} (limit {limit:.0f}): "
          f"{args.actual} vs {args.reference}")
    return 0 if bad <= limit else 1


if __name__ == "__main__":
    sys.exit(main())
