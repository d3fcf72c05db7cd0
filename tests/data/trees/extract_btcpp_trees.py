#!/usr/bin/env python3
"""Builds tests/data/trees/btcpp/ from a checkout of BehaviorTree.CPP (MIT).

Usage: extract_btcpp_trees.py BTCPP_CHECKOUT OUT_DIR
Takes every XML file under tests/ and examples/ and every C++ raw string literal
(R"(...)" or R"delim(...)delim") in tests/*.cpp and examples/*.cpp that holds a <root>
element, and writes each one as OUT_DIR/<source>_<n>.xml (files keep their relative path).
"""
import os
import re
import sys

RAW = re.compile(r'R"([^(\s]{0,16})\((.*?)\)\1"', re.S)


def main(src, out):
    os.makedirs(out, exist_ok=True)
    count = 0
    for top in ("tests", "examples"):
        for dirpath, _, files in os.walk(os.path.join(src, top)):
            for name in sorted(files):
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, src)
                if name.endswith(".xml"):
                    dest = os.path.join(out, rel)
                    os.makedirs(os.path.dirname(dest), exist_ok=True)
                    with open(path, encoding="utf-8") as f, open(dest, "w", encoding="utf-8") as g:
                        g.write(f.read())
                    count += 1
                elif name.endswith((".cpp", ".hpp", ".h")):
                    with open(path, encoding="utf-8", errors="replace") as f:
                        text = f.read()
                    n = 0
                    for match in RAW.finditer(text):
                        body = match.group(2)
                        if "<root" not in body or "</root>" not in body:
                            continue  # not a tree, or a fragment the C++ code concatenates
                        n += 1
                        line = text.count("\n", 0, match.start()) + 1
                        stem = rel.replace("/", "_").rsplit(".", 1)[0]
                        dest = os.path.join(out, "embedded", f"{stem}_{n:02d}.xml")
                        os.makedirs(os.path.dirname(dest), exist_ok=True)
                        with open(dest, "w", encoding="utf-8") as g:
                            g.write(body.strip() + f"\n<!-- from BehaviorTree.CPP {rel}:{line} -->\n")
                        count += 1
    print(f"{count} trees written to {out}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
