#!/usr/bin/env python3
"""Rebuilds the binary PLY files of this folder (see testdata/README.md).

The originals are binary files in the test suites of assimp, Draco and OpenMesh; only text
files could be fetched here, so these are reconstructions: the same header layout (line ends,
blanks, comments, elements and property types) and the same element layout, with the geometry
of the projects' own ASCII counterparts. Run from anywhere: python3 make_binary_peers.py
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# The unit cube of assimp's test/models/PLY/cube.ply, and its six quads.
CUBE = [(0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0), (1, 0, 0), (1, 0, 1), (1, 1, 1), (1, 1, 0)]
QUADS = [(0, 1, 2, 3), (7, 6, 5, 4), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3), (3, 7, 4, 0)]
# Each quad as two triangles (a b c), (a c d): 12 faces, the first one 0 1 2.
TRIANGLES = [t for a, b, c, d in QUADS for t in ((a, b, c), (a, c, d))]


def write(name, header_lines, line_end, body):
    data = "".join(line + line_end for line in header_lines).encode("ascii") + body
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def assimp_crlf_cube():
    # assimp's cube.ply header style (blanks before each line end, uint8/int32 list named
    # vertex_index) with CRLF line ends, as SolidWorks writes them (assimp issue 3711).
    header = [
        "ply",
        "format binary_little_endian 1.0          ",
        "element vertex 8          ",
        "property float32 x         ",
        "property float32 y         ",
        "property float32 z         ",
        "element face 12             ",
        "property list uint8 int32 vertex_index ",
        "end_header",
    ]
    body = b"".join(struct.pack("<3f", *v) for v in CUBE)
    body += b"".join(struct.pack("<B3i", 3, *t) for t in TRIANGLES)
    write("cube_binary_header_with_RN_newline.ply", header, "\r\n", body)


def draco_delim_test():
    # A Rhino 6 export: bare-CR line ends, a material element after the faces.
    header = [
        "ply",
        "format binary_little_endian 1.0",
        "comment File exported by Rhinoceros Version 6.0",
        "element vertex 8",
        "property float x",
        "property float y",
        "property float z",
        "element face 12",
        "property list uchar uint vertex_indices",
        "element material 1",
        "property uchar ambient_red",
        "property uchar ambient_green",
        "property uchar ambient_blue",
        "property float ambient_coeff",
        "property uchar diffuse_red",
        "property uchar diffuse_green",
        "property uchar diffuse_blue",
        "property float diffuse_coeff",
        "property uchar specular_red",
        "property uchar specular_green",
        "property uchar specular_blue",
        "property float specular_coeff",
        "property float specular_power",
        "end_header",
    ]
    body = b"".join(struct.pack("<3f", 2 * x - 1, 2 * y - 1, 2 * z - 1) for x, y, z in CUBE)
    body += b"".join(struct.pack("<B3I", 3, *t) for t in TRIANGLES)
    body += struct.pack("<3Bf3Bf3Bff", 50, 50, 50, 1.0, 200, 200, 200, 1.0, 255, 255, 255, 0.5, 20)
    write("delim_test.ply", header, "\r", body)


# OpenMesh's cube-minimal-custom_props.ply (src/Unittests/TestFiles), its ASCII counterpart.
OM_VERTICES = [
    # x y z nx ny nz quality index test_values
    (-1, -1, -1, 0, 0, 1, 1.0, 0, (1, 2)),
    (1, -1, -1, 0, 1, 0, 0.5, 1, (3, 4)),
    (1, 1, -1, 0, 1, 1, 0.7, 2, (5, 6)),
    (-1, 1, -1, 1, 0, 0, 1.0, 3, (7, 8)),
    (-1, -1, 1, 1, 0, 1, 0.1, 4, (9, 10)),
    (1, -1, 1, 1, 1, 0, 0.0, 5, (11, 12)),
    (1, 1, 1, 1, 1, 1, 2.0, 6, (13, 14)),
    (-1, 1, 1, 1, 1, 2, 5.0, 7, (15, 16)),
]
OM_FACES = [(0, 1, 2, 3), (5, 4, 7, 6), (6, 2, 1, 5), (3, 7, 4, 0), (7, 3, 2, 6), (5, 1, 0, 4)]
OM_TEXCOORDS = (1.0, 1.0, -1.0, -1.0, 0.0, 0.0, -0.5, -0.5)


def openmesh_custom_props_binary():
    # The layout OpenMesh's LoadSimplePLYWithCustomPropsBinary test reads: the ASCII file's
    # properties plus a uint faceIndex per face.
    header = [
        "ply",
        "format binary_little_endian 1.0",
        "element vertex 8",
        "property float32 x",
        "property float32 y",
        "property float32 z",
        "property float32 nx",
        "property float32 ny",
        "property float32 nz",
        "property float32 quality",
        "property uint index",
        "property list uint8 int32 test_values",
        "element face 6",
        "property list uint8 int32 vertex_indices",
        "property list uint8 float32 texcoords",
        "property uint faceIndex",
        "end_header",
    ]
    body = b""
    for x, y, z, nx, ny, nz, q, i, tv in OM_VERTICES:
        body += struct.pack("<7fIB2i", x, y, z, nx, ny, nz, q, i, len(tv), *tv)
    for k, f in enumerate(OM_FACES):
        body += struct.pack("<B4i", 4, *f)
        body += struct.pack("<B8f", 8, *OM_TEXCOORDS)
        body += struct.pack("<I", k)
    write("cube-minimal-custom_props-binary.ply", header, "\n", body)


def openmesh_extra_elements_binary():
    # OpenMesh's test expects 8 vertices and 12 faces, then elements it skips. fcdeform 0.1.0
    # reported 3 bytes past the last declared element of the original: reproduced here as 3
    # line ends after the last element.
    header = [
        "ply",
        "format binary_little_endian 1.0",
        "comment extra elements after the faces",
        "element vertex 8",
        "property float x",
        "property float y",
        "property float z",
        "element face 12",
        "property list uchar int vertex_indices",
        "element edge 3",
        "property int vertex1",
        "property int vertex2",
        "element group 2",
        "property list uchar int members",
        "property float weight",
        "end_header",
    ]
    body = b"".join(struct.pack("<3f", 2 * x - 1, 2 * y - 1, 2 * z - 1) for x, y, z in CUBE)
    body += b"".join(struct.pack("<B3i", 3, *t) for t in TRIANGLES)
    body += b"".join(struct.pack("<2i", a, b) for a, b in ((0, 1), (1, 2), (2, 3)))
    body += struct.pack("<B3if", 3, 0, 1, 2, 0.5) + struct.pack("<B2if", 2, 4, 5, 1.5)
    body += b"\n\n\n"
    write("cube-minimal-extra-elements-binary.ply", header, "\n", body)


if __name__ == "__main__":
    assimp_crlf_cube()
    draco_delim_test()
    openmesh_custom_props_binary()
    openmesh_extra_elements_binary()
