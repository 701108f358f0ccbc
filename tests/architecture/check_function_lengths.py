#!/usr/bin/env python3
"""Every function of the library, the generator, the apps, the benchmarks and
the Python module is under 80 lines, from the line that names it to its
closing brace: measured by Universal Ctags' parser (its `end` field), which
sees member functions, functions inside namespaces and indented definitions,
not only those whose brace is in column 0.
Usage: check_function_lengths.py SOURCE_DIR [CTAGS]"""
import json
import subprocess
import sys
from pathlib import Path

LIMIT = 79  # "under 80"
FOLDERS = ["runtime", "generator", "apps", "bench", "python/src"]
# Known oversized functions, to be split: "path:function" (none today).
KNOWN = set()


def main():
    source = Path(sys.argv[1])
    ctags = sys.argv[2] if len(sys.argv) > 2 else "ctags"
    files = sorted(str(p.relative_to(source)) for folder in FOLDERS for p in (source / folder).rglob("*")
                   if p.suffix in (".cpp", ".hpp") and "node_modules" not in p.parts)
    out = subprocess.run([ctags, "--output-format=json", "--fields=+ne", "--kinds-C++=f", "--languages=C++",
                          "--language-force=C++", "-f", "-", *files], cwd=source, capture_output=True, text=True, check=True)
    measured, failures, unmeasured = 0, [], []
    for line in out.stdout.splitlines():
        tag = json.loads(line)
        if tag.get("_type") != "tag" or tag.get("kind") != "function":
            continue
        if "end" not in tag:
            unmeasured.append(f"{tag['path']}:{tag['line']} {tag['name']}")
            continue
        measured += 1
        length = tag["end"] - tag["line"] + 1
        if length > LIMIT and f"{tag['path']}:{tag['name']}" not in KNOWN:
            failures.append(f"{tag['path']}:{tag['line']}: function '{tag['name']}' has {length} lines (at most {LIMIT})")
    if measured < 1000:  # the parser found next to nothing: the check would pass vacuously
        failures.append(f"ctags measured only {measured} functions in {len(files)} files")
    if failures:
        print("function lengths:\n  " + "\n  ".join(failures))
        return 1
    print(f"function lengths: {measured} functions in {len(files)} files, each at most {LIMIT} lines"
          f" ({len(unmeasured)} declarations without a body measured)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
