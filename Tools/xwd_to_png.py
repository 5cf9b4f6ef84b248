"""Converts an X Window Dump (XWD, e.g. the screen file Xvfb keeps with
-fbdir) to PNG, optionally cropped to the part of the screen that is not the
black root window (Xvfb -br). Used by Tools/make-screenshots.sh, so that a
screenshot of the whole paraview window needs neither xwd nor ImageMagick.

    /usr/bin/python3 Tools/xwd_to_png.py SCREEN.xwd OUT.png [--crop]

Handles TrueColor dumps of 24 or 32 bits per pixel (what Xvfb -screen WxHx24
writes). Needs numpy; writes the PNG with zlib.
"""
import argparse
import struct
import sys
import zlib

import numpy

FIELDS = ("header_size file_version pixmap_format pixmap_depth pixmap_width pixmap_height "
          "xoffset byte_order bitmap_unit bitmap_bit_order bitmap_pad bits_per_pixel "
          "bytes_per_line visual_class red_mask green_mask blue_mask bits_per_rgb "
          "colormap_entries ncolors window_width window_height window_x window_y "
          "window_bdrwidth").split()
TRUE_COLOR = 4


def read_xwd(filename):
    """The dump as a height x width x 3 uint8 array (row 0 at the top)."""
    with open(filename, "rb") as f:
        raw = f.read()
    for order in (">", "<"):  # the header is big-endian by convention
        header = dict(zip(FIELDS, struct.unpack(order + "25I", raw[:100])))
        if header["file_version"] == 7:
            break
    else:
        raise ValueError("%s is not an XWD file (version 7)" % filename)
    if header["visual_class"] != TRUE_COLOR or header["bits_per_pixel"] not in (24, 32):
        raise ValueError("only TrueColor 24/32-bit dumps are supported: %s" % header)
    width, height = header["pixmap_width"], header["pixmap_height"]
    start = header["header_size"] + 12 * header["ncolors"]
    stride = header["bytes_per_line"]
    data = numpy.frombuffer(raw, dtype=numpy.uint8, count=stride * height, offset=start)
    rows = data.reshape(height, stride)
    bytes_per_pixel = header["bits_per_pixel"] // 8
    pixel_bytes = rows[:, :width * bytes_per_pixel].reshape(height, width, bytes_per_pixel)
    # Assemble each pixel's value from its bytes in the dump's byte order.
    weights = [256 ** k for k in range(bytes_per_pixel)]
    if header["byte_order"] == 1:  # MSBFirst
        weights.reverse()
    value = numpy.zeros((height, width), dtype=numpy.uint64)
    for k, w in enumerate(weights):
        value += pixel_bytes[:, :, k].astype(numpy.uint64) * numpy.uint64(w)
    channels = []
    for mask in (header["red_mask"], header["green_mask"], header["blue_mask"]):
        shift = (mask & -mask).bit_length() - 1
        bits = bin(mask).count("1")
        channel = (value & numpy.uint64(mask)) >> numpy.uint64(shift)
        channels.append((channel * 255 // (2 ** bits - 1)).astype(numpy.uint8))
    return numpy.dstack(channels)


def crop_to_content(pixels):
    """The bounding box of the pixels that are not black (the root window)."""
    content = pixels.max(axis=2) > 0
    rows, cols = numpy.nonzero(content.any(axis=1))[0], numpy.nonzero(content.any(axis=0))[0]
    if len(rows) == 0:
        raise ValueError("the screen is black: nothing to crop to")
    return pixels[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1]


def write_png(pixels, filename):
    height, width, _ = pixels.shape
    scanlines = numpy.zeros((height, 1 + 3 * width), dtype=numpy.uint8)  # filter byte 0
    scanlines[:, 1:] = pixels.reshape(height, 3 * width)

    def chunk(kind, payload):
        body = kind + payload
        return struct.pack(">I", len(payload)) + body + struct.pack(">I", zlib.crc32(body))

    with open(filename, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(scanlines.tobytes(), 9)))
        f.write(chunk(b"IEND", b""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("xwd")
    parser.add_argument("png")
    parser.add_argument("--crop", action="store_true",
                        help="crop to the non-black part of the screen")
    args = parser.parse_args()
    pixels = read_xwd(args.xwd)
    if args.crop:
        pixels = crop_to_content(pixels)
    write_png(pixels, args.png)
    print("xwd_to_png.py: wrote %s (%dx%d)" % (args.png, pixels.shape[1], pixels.shape[0]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
