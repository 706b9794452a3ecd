#!/usr/bin/env python3
"""check_layout_access.py — fails when a shared struct packs meanings into
vector components again (issue 12: a field per meaning).

  scripts/check_layout_access.py [REPO_ROOT]

Checks, printing one line per finding and exiting 1 if there is any:
  1. every struct member in shaders/shared/*.h is a scalar, a vec2/uvec2 or
     vec3 of one meaning, a vec4 that is a real 4-vector (a colour, a
     quaternion, a matrix row, a point or vector whose w is unused), or a
     struct; a uvec4/ivec4 member, or a vec4 whose comment names what a
     component holds ("w = ...", "x = ..."), is a packed field;
  2. every struct there has its static_asserts (sizeof and alignof, and one
     offsetof per member) in the same header, right after it;
  3. no source under host/, shaders/, tests/ or bench/ reads the old packed
     members (InstanceData.info.x, SceneGlobals.settings.y, ...) by
     component, nor hides an integer in a float component
     (floatBitsToUint(x.w), bit_cast<float>(x.y)).
Test-local query structs (tests/shaders/*.comp and the C++ mirrors in
TEST_LOCAL) are not shared structs and are not checked by 3.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
SHARED = ROOT / "shaders" / "shared"

# old packed members of the shared structs, read by component
OLD_MEMBERS = re.compile(
    r"\.(info|settings|sampling|counts|path_params|lens|pick|offsets|bump|textures|tile|samples|"
    r"blas_triangles_addresses|attributes_address|shutter)\.[xyzw]{1,4}\b"
    r"|globals\.(image|params|path)\.[xyzw]"
    r"|(floatBitsToUint|uintBitsToFloat)\([\w.\[\]]*\.[xyzw]\)"
    r"|bit_cast<float>\([\w.\[\]]*\.[xyzw]\)")
# C++ mirrors of the query structs of tests/shaders/*.comp, which are local to
# their test (not in shaders/shared/), and the ray-casting benchmark's own
# BenchResult (bench/shaders/raycast_layout.h), still a packed uvec4
TEST_LOCAL = {"tests/gpu/primitives_test.cpp", "tests/gpu/texture_test.cpp", "bench/rays.cpp"}
PACKED_COMMENT = re.compile(r"\b[xyzw]{1,4}\s*=")
MEMBER = re.compile(r"^\s*(\w+)\s+(\w+)(\[\d+\])?;(.*)$")


def check_headers(findings):
    for header in sorted(SHARED.glob("*.h")):
        text = header.read_text()
        for m in re.finditer(r"^struct (\w+) \{\n(.*?)^\};\n", text, re.S | re.M):
            name, body = m.group(1), m.group(2)
            members = []
            lines = body.splitlines()
            for i, line in enumerate(lines):
                mm = MEMBER.match(line)
                if not mm:
                    continue
                type_, field, _, comment = mm.groups()
                members.append(field)
                # a member's comment may run on to the following comment-only lines
                for follow in lines[i + 1:]:
                    if not follow.strip().startswith("///"):
                        break
                    comment += follow
                where = f"{header.relative_to(ROOT)}: {name}.{field}"
                if type_ in ("uvec4", "ivec4"):
                    findings.append(f"{where}: a {type_} packs four words; give each its own name")
                elif type_ == "vec4" and PACKED_COMMENT.search(comment):
                    findings.append(f"{where}: its comment says a component holds a meaning "
                                    f"({comment.strip()}); give it its own field")
            after = text[m.end():m.end() + 200 + 80 * len(members)]
            if not after.startswith("#ifdef __cplusplus\n"):
                findings.append(f"{header.relative_to(ROOT)}: {name} has no static_asserts after it")
                continue
            block = after[:after.index("#endif")]
            if f"sizeof({name})" not in block or f"alignof({name})" not in block:
                findings.append(f"{header.relative_to(ROOT)}: {name}: sizeof/alignof not asserted")
            for field in members:
                if f"offsetof({name}, {field})" not in block:
                    findings.append(f"{header.relative_to(ROOT)}: {name}.{field}: offset not asserted")


def check_sources(findings):
    for top in ("host", "shaders", "tests", "bench"):
        for path in sorted((ROOT / top).rglob("*")):
            if path.suffix not in (".cpp", ".h", ".glsl", ".comp") or not path.is_file():
                continue
            rel = path.relative_to(ROOT)
            if rel.parts[:2] in (("tests", "shaders"), ("shaders", "shared")) or \
               rel.as_posix() in TEST_LOCAL:
                continue
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                code = line.split("//")[0]
                m = OLD_MEMBERS.search(code)
                if m:
                    findings.append(f"{rel}:{number}: packed component access '{m.group(0)}'")


def main():
    findings = []
    check_headers(findings)
    check_sources(findings)
    for f in findings:
        print(f)
    print(f"check_layout_access: {len(findings)} finding(s)")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
