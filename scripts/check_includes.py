#!/usr/bin/env python3
"""Imports run only downward (DESIGN.md, "Data flow"):

    app -> gpu, cpu -> render, bvh, io -> scene -> core -> shaders/shared

Parses every #include "..." line of host/ and fails, naming the file, the
line and the include, where a module includes one that the layer graph below
does not allow. render may use bvh (compile_scene builds the trees); bvh and io
are independent of each other and of render. oiio is the image module
(libvkray_oiio.so), which implements core/image_codec.h's interface and
includes nothing else of vkray's. Run by CTest as
Layers.IncludesRunDownward (label unit); usage: check_includes.py SOURCE_DIR.
"""
import pathlib
import re
import sys

# Each module and the modules it may include, itself always allowed. "shared"
# is shaders/shared/ (included as "shared/...").
ALLOWED = {
    "app": {"gpu", "cpu", "render", "bvh", "io", "scene", "core", "shared"},
    "gpu": {"render", "bvh", "scene", "core", "shared"},
    "cpu": {"render", "bvh", "scene", "core", "shared"},
    "render": {"bvh", "scene", "core", "shared"},
    "bvh": {"core", "shared"},
    "io": {"scene", "core", "shared"},
    "scene": {"core", "shared"},
    "core": {"shared"},
    "oiio": {"core"},
}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def violations(source_dir: pathlib.Path):
    host = source_dir / "host"
    for path in sorted(host.rglob("*")):
        if path.suffix not in (".h", ".cpp") or not path.is_file():
            continue
        module = path.relative_to(host).parts[0]
        if module not in ALLOWED:
            yield f"{path.relative_to(source_dir)}: module '{module}' is not in the layer graph"
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            target = match.group(1).split("/")[0]
            if "/" not in match.group(1) or target == module:
                continue
            if target not in ALLOWED[module] and (target in ALLOWED or target == "shared"):
                yield (f"{path.relative_to(source_dir)}:{number}: {module} includes "
                       f"\"{match.group(1)}\" ({target} is not below {module})")


def main() -> int:
    if len(sys.argv) != 2:
        print("usage: check_includes.py SOURCE_DIR", file=sys.stderr)
        return 2
    found = list(violations(pathlib.Path(sys.argv[1])))
    for v in found:
        print(v)
    if found:
        print(f"{len(found)} upward or sideways include(s)")
        return 1
    print("host/: every include runs downward")
    return 0


if __name__ == "__main__":
    sys.exit(main())
