#!/usr/bin/env python3
"""check_twins.py — fails where a GLSL module and its C++ twin stop reading
alike (DESIGN.md, "Rules that keep GPU and CPU in step"; issue 12).

  scripts/check_twins.py [REPO_ROOT] [--list]

For every shaders/lib/*.glsl and shaders/*.comp that has a twin (host/cpu/
NAME.cpp and .h, else host/core/NAME.cpp and .h; TWINS below names those
without one), the functions each side defines are listed in the order of
definition (for a C++ twin: its .cpp's, with each inline function of its .h
after the function declared before it there) and compared:
  1. the same function names in the same order (a helper one language needs
     and the other has built in is named in EXCEPTIONS with the reason; a
     function named differently on purpose in ALIASES);
  2. for each function, the same parameter names in the same order; the C++
     side may put the buffers and options it needs in front (LEADING);
     PARAMETER_EXCEPTIONS names the functions that differ on purpose;
  3. the module's "C++ twin:" comment names a file that exists.
Overloads are compared one by one, in order. Prints one line per finding and
exits 1 if there is any; --list prints every pair's functions. Run by CTest as
Twins.ReadAlike (label unit).
"""
import pathlib
import re
import sys

ARGS = [a for a in sys.argv[1:] if not a.startswith("--")]
ROOT = pathlib.Path(ARGS[0] if ARGS else pathlib.Path(__file__).parent.parent)
LIST = "--list" in sys.argv

# GLSL modules whose twin is not host/{cpu,core}/NAME.*, or that have none
TWINS = {
    "shaders/lib/scene_types.glsl": None,          # chooses code (type tags), computes nothing
    "shaders/lib/scene_bindings.glsl": None,       # descriptor declarations only
    "shaders/lib/scene_texels.glsl": None,         # reads the arrays through texel buffers; C++ indexes them
    "shaders/lib/texture_bindings.glsl": None,     # descriptor declarations only
    "shaders/lib/environment_bindings.glsl": None, # descriptor declarations only
    "shaders/lib/constants.glsl": None,            # constants, no functions
    "shaders/lib/lane_counters.glsl": None,        # a benchmark's instrument: counts SIMD lanes, which C++ lacks
    "shaders/lib/work_runs.glsl": None,            # shares a dispatch among subgroups; the CPU renderer's threads use a std::atomic
}

# Modules whose "C++ twin:" comment may name a file that does not exist yet
STALE_TWIN_COMMENT = {
    # the BVH traversal is being rewritten (node layout, slab test) on another
    # branch, which owns bvh.glsl and its twin; today the twin is host/cpu/bvh.h
    "shaders/lib/bvh.glsl",
}

# Parameters the C++ side may put in front of the GLSL ones: the buffers that
# GLSL reads as globals, and the specialization constants as options.
LEADING = {"scene", "kernel", "globals", "textures", "words", "env", "cdf",  # buffers
           "options", "traversal", "mesh_bounds"}                           # constants

# Functions one side has and the other does not, by pair, with the reason.
EXCEPTIONS = {
    # GLSL has .xz swizzles; C++ spells the one it needs
    "shaders/lib/shape_surface.glsl": {"xz": "C++ helper for GLSL's p.xz swizzle"},
    # GLSL has unpackUnorm4x8 built in
    "shaders/lib/textures.glsl": {"unpack_unorm_4x8": "C++ helper for GLSL's unpackUnorm4x8"},
    # a specialization-constant gate that compiles the sampling out of scenes
    # without emissive surfaces; C++ has no specialization and tests the count
    "shaders/lib/whitted_emitters.glsl": {
        "whitted_emitters_present": "GLSL's SPEC_EMITTER_TYPES gate; C++ tests emitter_count"},
    # the kernel's entry: persistent subgroups taking runs of the dispatch's
    # pixels from an atomic counter; CpuRenderer::render_bands hands out row
    # segments from one in the same way
    "shaders/lib/sample_pixel.glsl": {
        "main": "the persistent-subgroup loop; its C++ counterpart is CpuRenderer::render_bands"},
}

# Functions whose parameters differ on purpose, by pair, with the reason.
PARAMETER_EXCEPTIONS = {
    "shaders/lib/sample_pixel.glsl": {
        "sample_pixel": "GLSL reads the samples and the film from its push constants and buffers; C++ is told them"},
}

# Functions named differently on purpose, by pair: GLSL name -> C++ name.
ALIASES = {
    # each kernel defines the integrate() that sample_pixel.glsl's main calls;
    # the C++ kernels share one namespace, so each is named after its kernel
    "shaders/debug.comp": {"integrate": "debug"},
    "shaders/path.comp": {"integrate": "path"},
    "shaders/whitted.comp": {"integrate": "whitted"},
}

KEYWORDS = {"if", "for", "while", "switch", "return", "sizeof", "else", "do", "catch",
            "static_assert", "decltype", "alignof", "offsetof"}


def strip_comments(text):
    # an unused C++ parameter keeps its name in a comment: vec2 /*film_point*/
    text = re.sub(r"/\*\s*(\w+)\s*\*/(?=\s*[,)])", r" \1", text)
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"^\s*#[^\n]*(\\\n[^\n]*)*", "", text, flags=re.M)
    return text


def split_params(params):
    """Parameter names of a parameter list (types, qualifiers, defaults dropped)."""
    names = []
    depth = 0
    current = ""
    for ch in params:
        if ch in "(<[{":
            depth += 1
        elif ch in ")>]}":
            depth -= 1
        if ch == "," and depth == 0:
            names.append(current)
            current = ""
        else:
            current += ch
    names.append(current)
    out = []
    for p in names:
        p = p.split("=")[0].strip()
        if not p or p == "void":
            continue
        p = re.sub(r"\[[^\]]*\]\s*$", "", p).strip()
        m = re.search(r"(\w+)\s*$", p)
        out.append(m.group(1) if m else p)
    return out


def functions(text):
    """(name, [parameter names], has a body) of every function declared or
    defined at file scope (namespaces are file scope), in order."""
    text = strip_comments(text)
    found = []
    depth = 0
    i = 0
    n = len(text)
    scope_stack = []  # True for a namespace brace
    statement_start = 0
    while i < n:
        ch = text[i]
        if ch == "{":
            head = text[statement_start:i]
            is_namespace = re.search(r"\bnamespace\b[\w\s:]*$", head) is not None or \
                re.search(r'extern\s+"C"\s*$', head) is not None
            scope_stack.append(is_namespace)
            if not is_namespace:
                depth += 1
            statement_start = i + 1
        elif ch == "}":
            if scope_stack:
                if not scope_stack.pop():
                    depth -= 1
            statement_start = i + 1
        elif ch == ";" and depth == 0:
            statement_start = i + 1
        elif ch == "(" and depth == 0:
            head = text[statement_start:i]
            m = re.search(r"([A-Za-z_]\w*)\s*$", head)
            # a function: a return type before the name, and the parameter list
            # followed by a body or a ';' (a declaration)
            if m and m.group(1) not in KEYWORDS and re.search(r"[\w&*>]\s+[&*]?\s*" + m.group(1) + r"\s*$", head) \
                    and not re.search(r"\b(struct|class|enum|using|typedef|layout|return)\b", head) \
                    and "=" not in head:
                j = i + 1
                level = 1
                while j < n and level:
                    if text[j] == "(":
                        level += 1
                    elif text[j] == ")":
                        level -= 1
                    j += 1
                rest = text[j:j + 80].lstrip()
                rest = re.sub(r"^(const|noexcept|override)\s*", "", rest)
                if rest.startswith("{") or rest.startswith(";"):
                    found.append((m.group(1), split_params(text[i + 1:j - 1]), rest.startswith("{")))
                i = j
                continue
        i += 1
    return found


def twin_of(glsl):
    rel = glsl.relative_to(ROOT).as_posix()
    if rel in TWINS:
        return TWINS[rel] and [ROOT / p for p in TWINS[rel]]
    stem = glsl.stem
    for layer in ("cpu", "core"):
        files = [ROOT / "host" / layer / f"{stem}{ext}" for ext in (".h", ".cpp")]
        files = [f for f in files if f.exists()]
        if files:
            return files
    return []


def cpp_functions(files):
    """The C++ twin's functions in the order the .cpp defines them; a function
    the .h defines inline goes after the one declared before it in the .h
    (first if none is)."""
    header = [f for f in files if f.suffix == ".h"]
    source = [f for f in files if f.suffix == ".cpp"]
    header_fns = functions(header[0].read_text()) if header else []
    order = [(name, params) for name, params, body in
             (functions(source[0].read_text()) if source else []) if body]
    previous = None  # index in `order` of the function declared before
    for name, params, body in header_fns:
        if not body:
            hits = [i for i, f in enumerate(order) if f[0] == name]
            previous = hits[0] if hits else previous
            continue
        at = 0 if previous is None else previous + 1
        order.insert(at, (name, params))
        previous = at
    return order


def compare(rel, glsl_fns, cpp_fns, findings):
    allowed = EXCEPTIONS.get(rel, {})
    g = [f for f in glsl_fns if f[0] not in allowed]
    c = [f for f in cpp_fns if f[0] not in allowed]
    g_names = [f[0] for f in g]
    c_names = [f[0] for f in c]
    if g_names != c_names:
        only_g = [x for x in g_names if x not in c_names]
        only_c = [x for x in c_names if x not in g_names]
        if only_g:
            findings.append(f"{rel}: only in GLSL: {', '.join(only_g)}")
        if only_c:
            findings.append(f"{rel}: only in C++: {', '.join(only_c)}")
        common_g = [x for x in g_names if x in c_names]
        common_c = [x for x in c_names if x in g_names]
        if common_g != common_c:
            findings.append(f"{rel}: order differs:\n    GLSL {' '.join(common_g)}\n    C++  {' '.join(common_c)}")
    by_name_c = {}
    for name, params in c:
        by_name_c.setdefault(name, []).append(params)
    used = {}
    for name, params in g:
        k = used.get(name, 0)
        used[name] = k + 1
        if name not in by_name_c or k >= len(by_name_c[name]):
            continue
        cp = by_name_c[name][k]
        lead = cp[:len(cp) - len(params)] if len(cp) >= len(params) else None
        if name in PARAMETER_EXCEPTIONS.get(rel, {}):
            continue
        if lead is None or cp[len(lead):] != params or any(p not in LEADING for p in lead):
            findings.append(f"{rel}: {name}: parameters differ:\n    GLSL ({', '.join(params)})\n"
                            f"    C++  ({', '.join(cp)})")


def main():
    findings = []
    modules = sorted((ROOT / "shaders" / "lib").glob("*.glsl")) + sorted((ROOT / "shaders").glob("*.comp"))
    for glsl in modules:
        rel = glsl.relative_to(ROOT).as_posix()
        named = re.search(r"C\+\+ twin:\s*(?://\s*)?(host/[\w/]+\.(?:h|cpp))", glsl.read_text())
        if named and not (ROOT / named.group(1)).exists() and rel not in STALE_TWIN_COMMENT:
            findings.append(f"{rel}: its comment names the C++ twin {named.group(1)}, which does not exist")
        files = twin_of(glsl)
        if files is None:
            continue
        if not files:
            findings.append(f"{rel}: no C++ twin found (host/cpu/ or host/core/)")
            continue
        aliases = ALIASES.get(rel, {})
        g = [(aliases.get(name, name), params) for name, params, body in functions(glsl.read_text()) if body]
        c = cpp_functions(files)
        if LIST:
            print(f"{rel} <-> {', '.join(f.relative_to(ROOT).as_posix() for f in files)}")
            print("    GLSL " + " ".join(f[0] for f in g))
            print("    C++  " + " ".join(f[0] for f in c))
        compare(rel, g, c, findings)
    for f in findings:
        print(f)
    print(f"check_twins: {len(findings)} finding(s)")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
