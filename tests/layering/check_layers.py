#!/usr/bin/env python3
"""Checks that src/'s layers are what CMake says and that no edge runs up.

Each src/<folder> is one CMake target fcd_<folder>. This reads the fcd_* targets each folder's
CMakeLists.txt links, checks that they point down the ranks below, and that every
'#include "<folder>/..."' in a folder's sources names the folder itself or one it links
(directly or through what it links). Run: check_layers.py SOURCE_DIR
"""
import pathlib
import re
import sys

# The layers, bottom up. A folder may link only folders of a lower rank.
RANK = {
    "core": 0, "fsys": 1, "nurbs": 1, "mesh": 1,
    "anim": 2, "io": 2, "record": 2,
    "deform": 3,
    "job": 4, "render": 4, "compare": 4,
}


def links_of(cmake_text, folder):
    m = re.search(r"target_link_libraries\(fcd_%s\b(.*?)\)" % folder, cmake_text, re.S)
    return set(re.findall(r"\bfcd_(\w+)", m.group(1))) - {"flags"} if m else set()


def main(root):
    src = pathlib.Path(root) / "src"
    errors = []
    folders = sorted(p.name for p in src.iterdir() if (p / "CMakeLists.txt").exists())
    if set(folders) != set(RANK):
        errors.append("src/ folders %s differ from the ranks %s" % (folders, sorted(RANK)))
    links = {f: links_of((src / f / "CMakeLists.txt").read_text(), f) for f in folders}
    for f, deps in links.items():
        for d in deps:
            if d not in RANK or RANK[d] >= RANK.get(f, 0):
                errors.append("fcd_%s links fcd_%s, which is not below it" % (f, d))

    def reach(f, seen=None):
        seen = set() if seen is None else seen
        for d in links.get(f, ()):
            if d not in seen:
                seen.add(d)
                reach(d, seen)
        return seen

    # Pictures are the one layer that draws: nothing else, and no fuzzer or benchmark, links cairo.
    for cmake in sorted(pathlib.Path(root).glob("**/CMakeLists.txt")):
        rel = cmake.relative_to(root)
        if rel.parts[0].startswith("build") or rel.parts[0] == "tests" and len(rel.parts) == 2:
            continue  # build trees; the test program itself reads pictures back
        if "CAIRO" in cmake.read_text() and rel != pathlib.Path("src/render/CMakeLists.txt") \
                and rel != pathlib.Path("CMakeLists.txt"):
            errors.append("%s links cairo; only src/render may" % rel)

    include = re.compile(r'^\s*#\s*include\s+"(\w+)/', re.M)
    for f in folders:
        allowed = reach(f) | {f}
        for path in sorted((src / f).rglob("*")):
            if path.suffix not in (".h", ".cpp", ".in"):
                continue
            for target in include.findall(path.read_text(errors="replace")):
                if target in RANK and target not in allowed:
                    errors.append("%s includes %s/, which fcd_%s does not link"
                                  % (path.relative_to(root), target, f))
    for e in errors:
        print(e)
    if not errors:
        print("%d layers, %d links, all pointing down" % (len(folders),
                                                          sum(len(v) for v in links.values())))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
