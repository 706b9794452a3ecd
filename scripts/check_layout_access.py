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
  4. the structs local to a test or benchmark kernel (tests/shaders/*.comp
     and *.h, bench/shaders/*.comp and *.h) follow rule 1 too (no uvec4 or
     ivec4 member, no component named in a comment, no vec4 array), and each
     struct of tests/shaders/NAME.comp has a C++ mirror in tests/gpu/NAME.cpp
     with the same members, of the same types, in the same order.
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
            if rel.parts[:2] == ("shaders", "shared"):
                continue
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                code = line.split("//")[0]
                m = OLD_MEMBERS.search(code)
                if m:
                    findings.append(f"{rel}:{number}: packed component access '{m.group(0)}'")


CPP_TYPES = {"uint32_t": "uint", "int32_t": "int", "float": "float"}


def struct_members(body):
    """(type, name) of each member of a struct body, comments dropped; the
    type as GLSL spells it (glm:: and the fixed-width C++ names mapped)."""
    body = re.sub(r"//[^\n]*", "", body)
    out = []
    for statement in body.split(";"):
        statement = " ".join(statement.split())
        m = re.match(r"^((?:glm::)?\w+) (.+)$", statement)
        if not m:
            continue
        type_ = m.group(1).replace("glm::", "")
        type_ = CPP_TYPES.get(type_, type_)
        for name in m.group(2).split(","):
            name = name.strip()
            array = re.search(r"\[(\d+)\]$", name)
            name = re.sub(r"\[\d+\]$", "", name)
            out.append((type_ + (f"[{array.group(1)}]" if array else ""), name))
    return out


def structs(text):
    return {m.group(1): struct_members(m.group(2))
            for m in re.finditer(r"^struct (\w+) \{\n(.*?)^\};", text, re.S | re.M)}


def check_local_structs(findings):
    kernels = sorted((ROOT / "tests" / "shaders").glob("*")) + sorted((ROOT / "bench" / "shaders").glob("*"))
    for path in kernels:
        if path.suffix not in (".comp", ".h"):
            continue
        rel = path.relative_to(ROOT)
        text = path.read_text()
        for m in re.finditer(r"^struct (\w+) \{\n(.*?)^\};", text, re.S | re.M):
            name = m.group(1)
            for line in m.group(2).splitlines():
                mm = re.match(r"^\s*(\w+)\s+(\w+)(\[\d+\])?;(.*)$", line)
                if not mm:
                    continue
                type_, field, array, comment = mm.groups()
                where = f"{rel}: {name}.{field}"
                if type_ in ("uvec4", "ivec4"):
                    findings.append(f"{where}: a {type_} packs four words; give each its own name")
                elif type_ == "vec4" and array and field not in ("world_to_object", "object_to_world"):
                    findings.append(f"{where}: a vec4 array holds results by position; name them")
                elif PACKED_COMMENT.search(comment):
                    findings.append(f"{where}: its comment says a component holds a meaning "
                                    f"({comment.strip()}); give it its own field")
        if path.parent.name != "shaders" or path.parent.parent.name != "tests" or path.suffix != ".comp":
            continue
        mirror = ROOT / "tests" / "gpu" / f"{path.stem}.cpp"
        if not mirror.exists():
            continue
        glsl, cpp = structs(text), structs(mirror.read_text())
        for name, members in glsl.items():
            if name not in cpp:
                findings.append(f"{rel}: struct {name} has no mirror in {mirror.relative_to(ROOT)}")
            elif cpp[name] != members:
                k = next((i for i, (a, b) in enumerate(zip(members, cpp[name])) if a != b),
                         min(len(members), len(cpp[name])))
                show = lambda ms: " ".join(ms[k]) if k < len(ms) else "(none)"
                findings.append(f"{rel}: struct {name} differs from its mirror in "
                                f"{mirror.relative_to(ROOT)} at member {k}: GLSL {show(members)}, "
                                f"C++ {show(cpp[name])}")


def main():
    findings = []
    check_headers(findings)
    check_sources(findings)
    check_local_structs(findings)
    for f in findings:
        print(f)
    print(f"check_layout_access: {len(findings)} finding(s)")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
