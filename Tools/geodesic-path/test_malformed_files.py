"""Malformed mesh files: usage: test_malformed_files.py GEODESIC_PATH_BINARY.

geodesic-path must never crash on a file: each malformed OBJ, PLY or STL
gets exit status 3 and a message naming the line or byte, and a fuzz pass
feeds it mutated files (truncated, wrong counts, bad indices, garbage) and
asserts a clean exit every time (0, 1 or 3, never a signal). Needs no VTK:
the files are written here.
"""

import os
import random
import re
import struct
import subprocess
import sys
import unittest

TOOL = sys.argv.pop(1) if len(sys.argv) > 1 else "geodesic-path"
OUT = os.path.join(os.environ.get("SURFACEGEODESICS_TEST_OUTPUT_DIR", "test-output"), "malformed")
os.makedirs(OUT, exist_ok=True)
WHERE = re.compile(r"(line|byte) \d+: ")


def run_tool(path):
    result = subprocess.run([TOOL, path, "--ids", "0", "5"], capture_output=True, text=True,
                            errors="replace", timeout=60)
    return result.returncode, result.stdout, result.stderr


def write(name, data):
    path = os.path.join(OUT, name)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    return path


def grid(n=4):
    """An n x n grid of unit squares as 2 n^2 triangles (points row by row)."""
    points = [(float(i), float(j), 0.1 * i * j) for j in range(n + 1) for i in range(n + 1)]
    triangles = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            triangles += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    return points, triangles


def obj_text(points, triangles):
    lines = ["v %r %r %r" % p for p in points] + ["vt 0.5 0.5", "vn 0 0 1"]
    lines += ["f %d/1/1 %d/1/1 %d/1/1" % tuple(v + 1 for v in t) for t in triangles]
    return "\n".join(lines) + "\n"


def ply_bytes(points, triangles, fmt):
    header = ("ply\nformat %s 1.0\ncomment written by test_malformed_files.py\n"
              "element vertex %d\nproperty double x\nproperty double y\nproperty double z\n"
              "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
              % (fmt, len(points), len(triangles))).encode()
    if fmt == "ascii":
        body = "".join("%r %r %r\n" % p for p in points)
        body += "".join("3 %d %d %d\n" % t for t in triangles)
        return header + body.encode()
    order = "<" if fmt == "binary_little_endian" else ">"
    body = b"".join(struct.pack(order + "3d", *p) for p in points)
    body += b"".join(struct.pack(order + "B3i", 3, *t) for t in triangles)
    return header + body


def stl_binary(points, triangles):
    data = b"binary STL written by test_malformed_files.py".ljust(80, b" ")
    data += struct.pack("<I", len(triangles))
    for t in triangles:
        data += struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *points[v]) for v in t)
        data += b"\0\0"
    return data


def stl_ascii(points, triangles):
    lines = ["solid grid"]
    for t in triangles:
        lines += ["  facet normal 0 0 1", "    outer loop"]
        lines += ["      vertex %r %r %r" % points[v] for v in t]
        lines += ["    endloop", "  endfacet"]
    return "\n".join(lines + ["endsolid grid"]) + "\n"


def valid_files():
    points, triangles = grid()
    return {
        "grid.obj": obj_text(points, triangles).encode(),
        "grid_ascii.ply": ply_bytes(points, triangles, "ascii"),
        "grid_le.ply": ply_bytes(points, triangles, "binary_little_endian"),
        "grid_be.ply": ply_bytes(points, triangles, "binary_big_endian"),
        "grid_binary.stl": stl_binary(points, triangles),
        "grid_ascii.stl": stl_ascii(points, triangles).encode(),
    }


class MalformedFiles(unittest.TestCase):
    def assert_refused(self, path, where):
        code, stdout, stderr = run_tool(path)
        self.assertEqual(code, 3, "exit status for %s: %s" % (path, stderr))
        self.assertEqual(stdout, "")
        self.assertIn(where, stderr)
        self.assertEqual(len(stderr.strip().splitlines()), 1, stderr)
        return stderr

    def test_the_valid_files_work(self):
        lengths = {}
        for name, data in valid_files().items():
            with self.subTest(file=name):
                code, stdout, stderr = run_tool(write(name, data))
                self.assertEqual(code, 0, stderr)
                lengths[name] = float(stdout.split()[0].split("=")[1])
        # OBJ and PLY keep the file's point order and doubles: the same path.
        for name in ("grid_ascii.ply", "grid_le.ply", "grid_be.ply"):
            self.assertEqual(lengths[name], lengths["grid.obj"], name)
        # STL numbers points by first appearance; binary STL has 32-bit floats.
        self.assertAlmostEqual(lengths["grid_binary.stl"], lengths["grid_ascii.stl"],
                               delta=1e-6 * lengths["grid_ascii.stl"])

    def test_obj_face_naming_missing_texture_coordinates(self):
        # Debian 12's vtkOBJReader segfaults on this one.
        path = write("missing_vt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1 2/2/2 3/3/3\n")
        stderr = self.assert_refused(path, "line 4: ")
        self.assertIn("texture coordinate 1 but only 0 'vt' lines", stderr)

    def test_stl_header_claiming_two_to_the_31_triangles(self):
        # vtkSTLReader tries to allocate 6.4e9 floats and aborts.
        path = write("huge_count.stl", b"\0" * 80 + struct.pack("<I", 2 ** 31))
        stderr = self.assert_refused(path, "byte 80: ")
        self.assertIn("declares 2147483648 triangles", stderr)
        self.assertIn("the file has 84", stderr)

    def test_obj_vertex_that_is_not_a_number(self):
        # VTK reads `v a b c` as the origin and computes a path anyway.
        path = write("letters.obj", "v 0 0 0\nv a b c\nv 0 1 0\nf 1 2 3\n")
        stderr = self.assert_refused(path, "line 2: ")
        self.assertIn("three finite numbers", stderr)

    def test_more_malformed_files(self):
        points, triangles = grid()
        ply = ply_bytes(points, triangles, "binary_little_endian")
        cases = {
            "index_out_of_range.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4: "),
            "zero_index.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4: "),
            "two_corners.obj": ("v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3: "),
            "overflow.obj": ("v 1e400 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "line 1: "),
            "huge_count.ply": (ply.replace(b"element vertex 25", b"element vertex 2000000000"),
                               "byte "),
            "bad_face_index.ply": (ply_bytes(points, [(0, 1, 99)], "ascii"), "byte "),
            "truncated.ply": (ply[:-7], "byte "),
            "nan.ply": (ply_bytes([(float("nan"), 0.0, 0.0)] + points[1:], triangles,
                                  "binary_little_endian"), "byte "),
            "truncated.stl": (stl_binary(points, triangles)[:-10], "byte 80: "),
            "four_vertices.stl": (stl_ascii(points, triangles[:1]).replace(
                "    endloop", "      vertex 0 0 0\n    endloop", 1), "line "),
        }
        for name, (data, where) in cases.items():
            with self.subTest(file=name):
                self.assert_refused(write(name, data), where)

    def test_fuzz_mutated_files(self):
        """Random truncations, byte flips, inserted garbage and changed digits."""
        rng = random.Random(20261215)
        counts = {0: 0, 1: 0, 3: 0}
        for name, data in valid_files().items():
            stem, extension = os.path.splitext(name)
            for k in range(40):
                mutated = bytearray(data)
                kind = k % 4
                if kind == 0:  # truncated
                    mutated = mutated[:rng.randrange(len(mutated))]
                elif kind == 1:  # flipped bytes
                    for _ in range(rng.randint(1, 8)):
                        mutated[rng.randrange(len(mutated))] = rng.randrange(256)
                elif kind == 2:  # inserted garbage
                    at = rng.randrange(len(mutated))
                    mutated[at:at] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 16)))
                else:  # changed counts, indices, coordinates: digits, or binary words
                    digits = [i for i, b in enumerate(mutated) if chr(b).isdigit()]
                    for _ in range(rng.randint(1, 4)):
                        if digits and extension == ".obj" or "ascii" in stem:
                            mutated[rng.choice(digits)] = ord(rng.choice("0123456789-"))
                        else:
                            at = rng.randrange(0, len(mutated) - 4)
                            mutated[at:at + 4] = struct.pack("<I", rng.getrandbits(32))
                path = write("fuzz_%s_%d%s" % (stem, k, extension), bytes(mutated))
                code, _, stderr = run_tool(path)
                with self.subTest(file=path):
                    self.assertIn(code, (0, 1, 3), "unclean exit %d: %s" % (code, stderr))
                    if code == 3:
                        self.assertTrue(stderr.startswith("geodesic-path: cannot read"), stderr)
                    if code != 0:
                        self.assertTrue(stderr.strip(), "a failure says why")
                counts[code] = counts.get(code, 0) + 1
        print("fuzz exits:", counts)
        self.assertGreater(counts[3], 100, "most mutations are refused as malformed")


if __name__ == "__main__":
    unittest.main()
