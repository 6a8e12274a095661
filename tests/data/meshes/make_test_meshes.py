#!/usr/bin/env python3
"""Writes the committed test meshes of tests/data/meshes (run from anywhere; no dependencies).

Good files (read back by tests/io, compared with the expected counts and positions):
  octahedron.{off,obj,ply}, octahedron_v22.msh, octahedron_v41.msh   vertices +-x, +-y, +-z
  tetrahedron.obj          corner forms f a/b/c, a//c, a/b, negative indices, comments, vt/vn
  icosphere1.{off,obj,ply}, icosphere1_v22.msh                        = make_icosphere(1) vertices
  icosphere1_p2_v22.msh, icosphere1_p2_v41.msh   6-node triangles, arbitrary node tags, extra
                           point/line elements and sections; = make_icosphere(1) P2 nodes
Bad files are in bad/ (one defect each, listed in bad/README.md).
The icosphere is rebuilt here with the exact algorithm and numbering of src/mesh/icosphere.cpp.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def normalized(v):
    n = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    s = math.sqrt(n)
    return (v[0] / s, v[1] / s, v[2] / s)


def icosphere(level):
    phi = (1.0 + math.sqrt(5.0)) / 2.0
    vertices = [(-1, phi, 0), (1, phi, 0), (-1, -phi, 0), (1, -phi, 0), (0, -1, phi), (0, 1, phi),
                (0, -1, -phi), (0, 1, -phi), (phi, 0, -1), (phi, 0, 1), (-phi, 0, -1), (-phi, 0, 1)]
    vertices = [normalized(v) for v in vertices]
    triangles = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
                 (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
                 (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(level):
        midpoint = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoint:
                va, vb = vertices[a], vertices[b]
                vertices.append(normalized((va[0] + vb[0], va[1] + vb[1], va[2] + vb[2])))
                midpoint[key] = len(vertices) - 1
            return midpoint[key]

        refined = []
        for t in triangles:
            a, b, c = mid(t[0], t[1]), mid(t[1], t[2]), mid(t[2], t[0])
            refined += [(t[0], a, c), (t[1], b, a), (t[2], c, b), (a, b, c)]
        triangles = refined
    # Edges in TriangleMesh order (first appearance over triangles, local edges 0, 1, 2) and
    # the P2 edge nodes: arc midpoints.
    edges = {}
    for t in triangles:
        for j in range(3):
            key = (min(t[j], t[(j + 1) % 3]), max(t[j], t[(j + 1) % 3]))
            if key not in edges:
                edges[key] = len(edges)
    edge_nodes = [None] * len(edges)
    for (a, b), e in edges.items():
        va, vb = vertices[a], vertices[b]
        edge_nodes[e] = normalized((va[0] + vb[0], va[1] + vb[1], va[2] + vb[2]))
    return vertices, triangles, edges, edge_nodes


OCTAHEDRON_VERTICES = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
OCTAHEDRON_TRIANGLES = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4),
                        (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]


def num(x):
    return repr(float(x)) if not isinstance(x, str) else x


def xyz(v):
    return " ".join(num(c) for c in v)


def write(name, text):
    with open(os.path.join(HERE, name), "w") as f:
        f.write(text)


def off(vertices, triangles, header_comment="", vertex_lines=None):
    lines = ["OFF"]
    if header_comment:
        lines.append("# " + header_comment)
    lines.append(f"{len(vertices)} {len(triangles)} 0")
    lines += vertex_lines or [xyz(v) for v in vertices]
    lines += [f"3 {t[0]} {t[1]} {t[2]}" for t in triangles]
    return "\n".join(lines) + "\n"


def obj(vertices, triangles, comment=""):
    lines = ["# " + comment] if comment else []
    lines += ["v " + xyz(v) for v in vertices]
    lines += [f"f {t[0] + 1} {t[1] + 1} {t[2] + 1}" for t in triangles]
    return "\n".join(lines) + "\n"


def ply(vertices, triangles, comment="", fmt="ascii"):
    lines = ["ply", f"format {fmt} 1.0"]
    if comment:
        lines.append("comment " + comment)
    lines += [f"element vertex {len(vertices)}", "property float x", "property float y",
              "property float z", f"element face {len(triangles)}",
              "property list uchar int vertex_indices", "end_header"]
    lines += [xyz(v) for v in vertices]
    lines += [f"{len(t)} " + " ".join(str(i) for i in t) for t in triangles]
    return "\n".join(lines) + "\n"


def msh22(vertices, triangles, tags=None, extra_elements=(), node_lines=None):
    """Gmsh 2.2 ASCII with 3-node triangles; `tags` maps vertex -> node tag."""
    tags = tags or [i + 1 for i in range(len(vertices))]
    lines = ["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$Nodes", str(len(vertices))]
    lines += node_lines or [f"{tags[i]} {xyz(v)}" for i, v in enumerate(vertices)]
    lines += ["$EndNodes", "$Elements", str(len(extra_elements) + len(triangles))]
    lines += list(extra_elements)
    base = len(extra_elements) + 1
    lines += [f"{base + k} 2 2 1 1 {tags[t[0]]} {tags[t[1]]} {tags[t[2]]}"
              for k, t in enumerate(triangles)]
    lines += ["$EndElements"]
    return "\n".join(lines) + "\n"


def write_good():
    ov, ot = OCTAHEDRON_VERTICES, OCTAHEDRON_TRIANGLES
    write("octahedron.off", off(ov, ot, "octahedron, outward"))
    write("octahedron.obj", obj(ov, ot, "octahedron, outward"))
    write("octahedron.ply", ply(ov, ot, "octahedron, outward"))
    # Gmsh 2.2 with non-contiguous tags, a point and a line element (ignored).
    tags = [11, 7, 30, 2, 100, 5]
    write("octahedron_v22.msh", msh22(ov, ot, tags, extra_elements=[
        "1 15 2 0 1 11", "2 1 2 0 1 11 30"]))
    # Gmsh 4.1: point entity, curve, surface; parametric block; point and line elements.
    lines = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat",
             "$PhysicalNames", "1", '2 1 "membrane"', "$EndPhysicalNames",
             "$Entities", "1 0 1 0",
             "1 1 0 0 0",
             "1 -1 -1 -1 1 1 1 0 2 1 -2",
             "1 -1 -1 -1 1 1 1 1 1 0",
             "$EndEntities",
             "$Nodes", "3 6 2 100",
             "0 1 0 1", "11", xyz(ov[0]),
             "1 1 1 1", "7", xyz(ov[1]) + " 0.5",
             "2 1 0 4", "30", "2", "100", "5"] + [xyz(ov[i]) for i in range(2, 6)] + [
             "$EndNodes",
             "$Elements", "3 10 1 10",
             "0 1 15 1", "1 11",
             "1 1 1 1", "2 11 7",
             "2 1 2 8"]
    tags = [11, 7, 30, 2, 100, 5]
    lines += [f"{3 + k} {tags[t[0]]} {tags[t[1]]} {tags[t[2]]}" for k, t in enumerate(ot)]
    lines += ["$EndElements"]
    write("octahedron_v41.msh", "\n".join(lines) + "\n")

    # Tetrahedron (0, e1, e2, e3) in OBJ with every corner form and relative indices.
    write("tetrahedron.obj", "\n".join([
        "# right-corner tetrahedron, outward; exercises corner forms",
        "mtllib tetrahedron.mtl", "o tetrahedron",
        "v 0 0 0", "v 1 0 0", "v 0 1 0", "v 0 0 1 1.0",
        "vt 0 0", "vt 1 0", "vt 0 1",
        "vn 0 0 -1", "vn 0 -1 0", "vn -1 0 0", "vn 1 1 1",
        "usemtl skin", "s off", "g faces",
        "f 1/1/1 3/3/1 2/2/1",
        "f 1//2 2//2 4//2",
        "f 1/1 4/2 3/3",
        "f -3 -2 -1   # relative: vertices 2 3 4",
        ""]))

    vertices, triangles, edges, edge_nodes = icosphere(1)
    write("icosphere1.off", off(vertices, triangles, "make_icosphere(1)"))
    write("icosphere1.obj", obj(vertices, triangles, "make_icosphere(1)"))
    write("icosphere1.ply", ply(vertices, triangles, "make_icosphere(1)"))
    write("icosphere1_v22.msh", msh22(vertices, triangles))

    # 6-node triangles. Vertex tags 3, 13, 23, ... in vertex order; edge-node tags 9000 - 2e,
    # written interleaved with the vertices (edge nodes first, in reverse edge order).
    nv, ne = len(vertices), len(edge_nodes)
    vtag = [3 + 10 * i for i in range(nv)]
    etag = [9000 - 2 * e for e in range(ne)]
    edge_of = lambda a, b: edges[(min(a, b), max(a, b))]

    def p2_tags(t):
        return [vtag[t[0]], vtag[t[1]], vtag[t[2]], etag[edge_of(t[0], t[1])],
                etag[edge_of(t[1], t[2])], etag[edge_of(t[2], t[0])]]

    # A 3-node line element along the first edge of triangle 0 (ignored by the reader).
    a, b = triangles[0][0], triangles[0][1]
    line_tags = f"{vtag[a]} {vtag[b]} {etag[edge_of(a, b)]}"
    order = []  # (tag, position) in file order: edge nodes reversed, vertices interleaved
    ei = list(range(ne - 1, -1, -1))
    vi = list(range(nv))
    while ei or vi:
        for _ in range(3):
            if ei:
                e = ei.pop(0)
                order.append((etag[e], edge_nodes[e]))
        if vi:
            v = vi.pop(0)
            order.append((vtag[v], vertices[v]))
    node_lines = [f"{tag} {xyz(x)}" for tag, x in order]
    lines = ["$MeshFormat", "2.2 0 8", "$EndMeshFormat",
             "$Comments", "icosphere level 1, 6-node triangles", "$EndComments",
             "$Nodes", str(len(order))] + node_lines + ["$EndNodes",
             "$Elements", str(len(triangles) + 2),
             f"1 15 2 0 1 {vtag[0]}",
             f"2 8 2 0 1 {line_tags}"]
    lines += [f"{3 + k} 9 2 0 1 " + " ".join(map(str, p2_tags(t))) for k, t in enumerate(triangles)]
    lines += ["$EndElements"]
    write("icosphere1_p2_v22.msh", "\n".join(lines) + "\n")

    # Version 4.1: the same nodes, in two blocks (a point entity holding vertex 0's tag,
    # then everything else on the surface), elements in two triangle blocks and a line block.
    first = order.index((vtag[0], vertices[0]))
    rest = order[:first] + order[first + 1:]
    tags_all = [t for t, _ in order]
    lines = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat",
             "$Nodes", f"2 {len(order)} {min(tags_all)} {max(tags_all)}",
             "0 1 0 1", str(vtag[0]), xyz(vertices[0]),
             f"2 1 0 {len(rest)}"] + [str(t) for t, _ in rest] + [xyz(x) for _, x in rest] + [
             "$EndNodes"]
    half = len(triangles) // 2
    lines += ["$Elements", f"3 {len(triangles) + 1} 1 {len(triangles) + 1}",
              "1 5 8 1", f"1 {line_tags}",
              f"2 1 9 {half}"]
    lines += [f"{2 + k} " + " ".join(map(str, p2_tags(t))) for k, t in enumerate(triangles[:half])]
    lines += [f"2 2 9 {len(triangles) - half}"]
    lines += [f"{2 + half + k} " + " ".join(map(str, p2_tags(t)))
              for k, t in enumerate(triangles[half:])]
    lines += ["$EndElements"]
    write("icosphere1_p2_v41.msh", "\n".join(lines) + "\n")


BAD = []  # (file, defect) for bad/README.md


def bad(name, defect, text):
    BAD.append((name, defect))
    write(os.path.join("bad", name), text)


def write_bad():
    ov, ot = OCTAHEDRON_VERTICES, OCTAHEDRON_TRIANGLES
    bad("open.off", "octahedron without its last triangle: edges (0, 5), (3, 5) and (0, 3) are open",
        off(ov, ot[:-1]))
    # Two tetrahedra sharing only the edge (0, 1).
    bad("nonmanifold_edge.off", "two tetrahedra sharing the edge (0, 1), which has 4 triangles",
        off([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0, -1, 0), (0, 0, -1)],
            [(0, 1, 2), (0, 3, 1), (1, 3, 2), (0, 2, 3), (0, 1, 4), (0, 5, 1), (1, 5, 4), (0, 4, 5)]))
    # Two octahedra glued at one vertex.
    second = [10, 0, 6, 7, 8, 9]
    glued = [(x + 2, y, z) for (x, y, z) in ov]
    bad("nonmanifold_vertex.off", "two octahedra touching at vertex 0 only",
        off(ov + [glued[2], glued[3], glued[4], glued[5], glued[0]],
            ot + [(second[a], second[b], second[c]) for (a, b, c) in ot]))
    flipped = list(ot)
    flipped[3] = (ot[3][1], ot[3][0], ot[3][2])
    bad("inconsistent_orientation.obj", "octahedron with triangle 3 (line 10) reversed",
        obj(ov, flipped))
    bad("inward.ply", "octahedron with every triangle reversed (normals inward)",
        ply(ov, [(t[0], t[2], t[1]) for t in ot]))
    bad("duplicate_triangle.off", "octahedron plus a copy of triangle 0 as triangle 8",
        off(ov, ot + [(2, 4, 0)]))
    bad("repeated_vertex.off", "face 2 on line 11 is '3 1 1 4'",
        off(ov, ot[:2] + [(1, 1, 4)] + ot[3:]))
    # T-junction: vertex 4 is the midpoint of edge (0, 1), closed by the sliver (0, 4, 1).
    bad("zero_area.off", "tetrahedron with a T-junction closed by the zero-area triangle 5 (0, 4, 1)",
        off([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0.5, 0, 0)],
            [(0, 2, 4), (4, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3), (0, 4, 1)]))
    bad("isolated_vertex.off", "octahedron plus vertex 6, used by no triangle",
        off(ov + [(2, 2, 2)], ot))
    bad("nan_coordinate.obj", "vertex 3 (line 3) has y = nan",
        obj(ov, ot).replace("v 0.0 1.0 0.0", "v 0.0 nan 0.0", 1))
    bad("empty.off", "an empty file (zero bytes)", "")
    bad("malformed_number.off", "line 6: y coordinate of vertex 3 is '1.O' (letter O)",
        off(ov, ot).replace("0.0 -1.0 0.0", "0.0 1.O 0.0", 1))
    lines = msh22(ov, ot).split("\n")
    lines[7] = "3 0.0"  # node 3
    bad("short_node_line.msh", "line 8: node 3 has 2 numbers instead of 'tag x y z'",
        "\n".join(lines))
    bad("truncated.off", "header announces 8 faces, the file ends after 5",
        "\n".join(off(ov, ot).split("\n")[:-4]) + "\n")
    text = msh22(ov, ot)
    bad("truncated.msh", "Gmsh 2.2 file cut inside $Elements",
        text[:text.index("5 2 2 1 1")])
    bad("quad.msh", "Gmsh 2.2 cube of 4-node quadrangles (element type 3)",
        "\n".join(["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$Nodes", "8"] +
                  [f"{i + 1} {i & 1} {(i >> 1) & 1} {(i >> 2) & 1}" for i in range(8)] +
                  ["$EndNodes", "$Elements", "6",
                   "1 3 2 0 1 1 3 4 2", "2 3 2 0 1 5 6 8 7", "3 3 2 0 1 1 2 6 5",
                   "4 3 2 0 1 3 7 8 4", "5 3 2 0 1 1 5 7 3", "6 3 2 0 1 2 4 8 6",
                   "$EndElements"]) + "\n")
    bad("polygon.obj", "cube with quadrilateral faces ('f 1 3 4 2' on line 9)",
        "\n".join([f"v {i & 1} {(i >> 1) & 1} {(i >> 2) & 1}" for i in range(8)] +
                  ["f 1 3 4 2", "f 5 6 8 7", "f 1 2 6 5", "f 3 7 8 4", "f 1 5 7 3", "f 2 4 8 6"]) + "\n")
    bad("polygon.ply", "face 0 is a quadrilateral",
        ply([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], [(0, 1, 2, 3), (0, 3, 2, 1)]))
    bad("binary.ply", "declares format binary_little_endian", ply(ov, ot, fmt="binary_little_endian"))
    bad("version40.msh", "Gmsh format version 4.0",
        "$MeshFormat\n4 0 8\n$EndMeshFormat\n")
    bad("unknown_statement.obj", "line 7: 'vx 1 2 3'", obj(ov, ot).replace("f 1 3", "vx 1 2 3\nf 1 3", 1))
    # Octahedron with 6-node triangles where triangles 0 and 1 name different edge nodes for
    # their shared edge (2, 4) = tags (3, 5).
    vt = [1, 2, 3, 4, 5, 6]
    eid = {}
    for t in ot:
        for j in range(3):
            key = (min(t[j], t[(j + 1) % 3]), max(t[j], t[(j + 1) % 3]))
            eid.setdefault(key, 101 + len(eid))
    pos = {vt[i]: ov[i] for i in range(6)}
    for (a, b), tag in eid.items():
        pos[tag] = tuple((ov[a][k] + ov[b][k]) / 2 for k in range(3))
    pos[200] = pos[eid[(2, 4)]]  # a second node at the same place
    elems = []
    for k, t in enumerate(ot):
        e = [eid[(min(t[j], t[(j + 1) % 3]), max(t[j], t[(j + 1) % 3]))] for j in range(3)]
        if k == 1:
            e = [200 if x == eid[(2, 4)] else x for x in e]
        elems.append(f"{k + 1} 9 2 0 1 {vt[t[0]]} {vt[t[1]]} {vt[t[2]]} {e[0]} {e[1]} {e[2]}")
    bad("inconsistent_edge_nodes.msh",
        "6-node octahedron: elements 1 and 2 give their shared edge (3, 5) edge nodes 101 and 200",
        "\n".join(["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$Nodes", str(len(pos))] +
                  [f"{tag} {xyz(x)}" for tag, x in sorted(pos.items())] +
                  ["$EndNodes", "$Elements", str(len(elems))] + elems + ["$EndElements"]) + "\n")
    with open(os.path.join(HERE, "bad", "README.md"), "w") as f:
        f.write("# Bad meshes: one defect each\n\nWritten by `../make_test_meshes.py`; "
                "each file is read by tests/io/mesh_reader_errors_test.cpp, which checks that the "
                "error message names the file and the defect.\n\n| file | defect |\n|---|---|\n")
        for name, defect in BAD:
            f.write(f"| {name} | {defect} |\n")


if __name__ == "__main__":
    os.makedirs(os.path.join(HERE, "bad"), exist_ok=True)
    write_good()
    write_bad()
