#!/usr/bin/env python3
"""Mutated scenario files and URDFs through the real `pabt` program (issue 23, docs/fuzzing.md).

The libFuzzer targets (fuzz/) call the loaders in-process; this check runs the program a user
runs, on whole files: each case is a shipped scenario or robot, mutated (structure-aware edits
of the YAML or the URDF's XML, and byte-level ones), written into its own folder, then given to
`pabt validate` and, when accepted, to `pabt run --max-sim-time 20 --quiet`. The oracle, per
call:

  * exit code 0 or 2 for validate (0, 1 or 2 for run), never a signal;
  * on exit 2, standard error is exactly one line `FILE:LINE:COL: message` (or `FILE: message`
    for a problem with no place, as docs/scenario-format.md "Errors" allows), FILE being the
    scenario as given on the command line or the URDF it names;
  * no sanitizer report, no C++ exception text (`std::`, `what()`, `terminate called`), no
    `pabt: error:` (the last-resort handler for an exception no loader turned into a message);
  * no call over its CPU-time bound (a hang: 10 s for validate, 120 s for a run of 20 simulated
    seconds), nor over 10 times that in wall time.

Everything is drawn from --seed: the same seed, inputs and program give the same cases (the
report lists them in case order whatever --jobs). Standard library only.

    scripts/mutation-check.py --pabt build/executive/pabt --scenarios 10000 --urdfs 1000 -j2
"""

import argparse
import concurrent.futures
import json
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

# --------------------------------------------------------------------------------------------
# Inputs


@dataclass
class Seed:
    """A shipped file to mutate: its text with every relative path made absolute, so that the
    mutated copy, written elsewhere, still finds its robot, packages and tree files."""

    origin: str  # path relative to the source tree (or generated:FAMILY-SEED)
    text: str
    urdf: str = ""  # the absolute URDF path a scenario names ("" if none or unreadable)
    accepted: bool = False  # the unmutated file passes `pabt validate`


PATH_KEY = re.compile(r"^(\s*(?:-\s+)?(?:urdf|file|plugin)\s*:\s*)([^\s#{}\[\],'\"]+)(.*)$")
FLOW_PACKAGES = re.compile(r"^(\s*packages\s*:\s*)\{(.*)\}(.*)$")
BLOCK_ENTRY = re.compile(r"^(\s+)([A-Za-z_][\w.-]*)(\s*:\s*)([^\s#{}\[\],'\"]+)(.*)$")


def absolute(value, base):
    if value.startswith("/") or "${" in value or "://" in value:
        return value
    return str((base / value).resolve())


def absolutise_scenario(text, base):
    """The scenario's `urdf:`, `file:`, `plugin:` and `packages:` paths, made absolute."""
    out, in_packages, packages_indent = [], False, 0
    for line in text.split("\n"):
        indent = len(line) - len(line.lstrip(" "))
        if in_packages and line.strip() and indent <= packages_indent:
            in_packages = False
        m = PATH_KEY.match(line)
        if m:
            line = m.group(1) + absolute(m.group(2), base) + m.group(3)
        elif FLOW_PACKAGES.match(line):
            m = FLOW_PACKAGES.match(line)
            entries = []
            for entry in m.group(2).split(","):
                name, _, folder = entry.partition(":")
                entries.append(f"{name.strip()}: {absolute(folder.strip(), base)}")
            line = m.group(1) + "{" + ", ".join(entries) + "}" + m.group(3)
        elif re.match(r"^\s*packages\s*:\s*(#.*)?$", line):
            in_packages, packages_indent = True, indent
        elif in_packages and BLOCK_ENTRY.match(line):
            m = BLOCK_ENTRY.match(line)
            line = m.group(1) + m.group(2) + m.group(3) + absolute(m.group(4), base) + m.group(5)
        out.append(line)
    return "\n".join(out)


def absolutise_urdf(text, base):
    """Mesh file names that are neither package:// nor absolute, made absolute."""

    def fix(m):
        return m.group(1) + absolute(m.group(2), base) + m.group(3)

    return re.sub(r'(filename\s*=\s*")([^"]+)(")', fix, text)


def scenario_origins(source):
    patterns = [
        "scenarios/*.yaml",
        "tests/scenarios/**/*.yaml",
        "tests/executive/data/good/*.yaml",
        "tests/executive/data/tree/*.yaml",
        "tests/executive/data/bad/*.yaml",
        "examples/**/*.yaml",
    ]
    found = []
    for pattern in patterns:
        found += sorted(source.glob(pattern))
    return found


def urdf_origins(source):
    return sorted(source.glob("scenarios/robots/**/*.urdf"))


def read_text(path):
    return path.read_bytes().decode("utf-8", "surrogateescape")


# --------------------------------------------------------------------------------------------
# Mutations. Each takes (rng, text) and returns the new text; text is a str whose undecodable
# bytes are surrogate escapes, so byte-level edits survive the round trip.

EXTREME_NUMBERS = [
    "nan", ".nan", ".NaN", "NaN", ".inf", "-.inf", "inf", "-inf", "+.inf", "1e308", "-1e308",
    "1e309", "-1e309", "4.9e-324", "1e-320", "0", "-0", "-0.0", "-1", "-0.001", "-1e-9",
    "18446744073709551616", "18446744073709551615", "-9223372036854775809", "9223372036854775807",
    "2147483648", "-2147483649", "1e6", "1000001", "1e7", "1e12", "2.5", "0.5", "0x7f", "0o17",
    "1_000", "+5", "3.", ".5", "1e", "--1", "1.0.0", "0.1e-400", "99999999999999999999999999",
]
TYPE_CHANGES = [
    "[1, 2, 3]", "{a: 1}", "\"text\"", "true", "false", "null", "~", "[]", "{}", "'0.5'",
    "!!binary aGVsbG8=", "!custom 3", "!!str 1", "!!int x", "!!float nan", "[[1, 2], [3]]",
    "{x: 1, y: 2, z: 3}", "|\n  block\n  text", ">\n  folded", "\"\"", "''", "-", "?", ":",
]
STRINGS = [
    '""', "''", '"名前"', '"café"', '"\u202eevil"', '"😀"', '"a\u0301"', '"\ufeffbom"', '"\x7f"',
    '"a\\0b"', '"\\0"', '"\\x00"', '"\\u0000"', '"a\\nb"', '"a\\rb"', '"\\N"', '"\\L"', '"\\t"',
    '"\\e[31mred"', '"%s%s%n"', '"../../../../etc/passwd"', '"/dev/zero"', '"$(echo x)"',
    '"a:b#c"', "nonexistent_thing", "cub", "goal_zon", "left", "right", "cube", "robot",
    "'in_region(cube, goal_zone)'", "'holding(left, nothing)'", "'frob(x)'", "'in_region(,)'",
    "'in_region(cube'", "'not(not(not(x)))'", "'any_of()'",
]


def huge_string(rng):
    n = rng.choice([300, 5000, 70000, 70000, 1_100_000])
    return '"' + rng.choice("xé名\\") * n + '"' if rng.random() < 0.5 else "x" * n


def deep_nesting(rng):
    d = rng.choice([64, 200, 1000, 5000, 20000])
    kind = rng.choice(["seq", "map", "mixed"])
    if kind == "seq":
        return "[" * d + "1" + "]" * d
    if kind == "map":
        return "{a: " * d + "1" + "}" * d
    return "[{a: " * (d // 2) + "1" + "}]" * (d // 2)


def long_list(rng):
    n = rng.choice([2, 4, 7, 1000, 10001, 20000, 200000])
    item = rng.choice(["0", "1.5", "x", "[0, 0]", "[0, 0, 0]", "{a: 1}", "nan"])
    return "[" + ", ".join([item] * n) + "]"


def laughs(rng):
    # An alias tree whose expansion is 10^levels items: the reader must bound it, not walk it.
    levels = rng.choice([3, 5, 7, 9])
    parts = ["&l0 [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]"]
    for k in range(1, levels):
        parts.append(f"&l{k} [" + ", ".join([f"*l{k - 1}"] * 10) + "]")
    return "[" + ", ".join(parts) + "]"


def new_value(rng):
    kind = rng.choices(
        ["number", "type", "string", "huge", "deep", "list", "alias", "laughs"],
        weights=[30, 20, 25, 4, 5, 8, 5, 3],
    )[0]
    if kind == "number":
        return rng.choice(EXTREME_NUMBERS)
    if kind == "type":
        return rng.choice(TYPE_CHANGES)
    if kind == "string":
        return rng.choice(STRINGS)
    if kind == "huge":
        return huge_string(rng)
    if kind == "deep":
        return deep_nesting(rng)
    if kind == "list":
        return long_list(rng)
    if kind == "alias":
        return rng.choice(["*undefined_anchor", "&a1 1", "*a1", "&a1 [1, 2]", "!!merge *a1"])
    return laughs(rng)


KEY_LINE = re.compile(r"^(\s*)(-\s+)?([A-Za-z_][\w.]*)\s*:(\s|$)")
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")
IDENT_IN_CALL = re.compile(r"(?<=[(,])\s*([A-Za-z_][\w#]*)")


def key_lines(lines):
    return [i for i, line in enumerate(lines) if KEY_LINE.match(line)]


def block_end(lines, i):
    """The end (exclusive) of the block a key line starts: its value's lines, or for a `- key:`
    line the whole list item."""
    m = KEY_LINE.match(lines[i])
    own = len(m.group(1)) if m.group(2) else len(m.group(1))
    j = i + 1
    while j < len(lines):
        s = lines[j]
        if s.strip() and not s.lstrip().startswith("#"):
            indent = len(s) - len(s.lstrip(" "))
            if indent <= own:
                break
        j += 1
    return j


def pick_key(rng, lines):
    keys = key_lines(lines)
    return rng.choice(keys) if keys else None


def m_delete_block(rng, text):
    lines = text.split("\n")
    i = pick_key(rng, lines)
    if i is None:
        return text
    del lines[i : block_end(lines, i)]
    return "\n".join(lines)


def m_duplicate_block(rng, text):
    lines = text.split("\n")
    i = pick_key(rng, lines)
    if i is None:
        return text
    j = block_end(lines, i)
    times = rng.choice([1, 1, 1, 2, 50, 2000])
    lines[j:j] = lines[i:j] * times
    return "\n".join(lines)


def m_swap_siblings(rng, text):
    lines = text.split("\n")
    i = pick_key(rng, lines)
    if i is None:
        return text
    j = block_end(lines, i)
    if j >= len(lines) or not KEY_LINE.match(lines[j]):
        return text
    k = block_end(lines, j)
    lines[i:k] = lines[j:k] + lines[i:j]
    return "\n".join(lines)


def m_set_value(rng, text):
    lines = text.split("\n")
    i = pick_key(rng, lines)
    if i is None:
        return text
    m = KEY_LINE.match(lines[i])
    head = lines[i][: m.end(3)] + ":"
    value = new_value(rng)
    if "\n" in value:  # a block scalar: its lines indented under the key
        first, *rest = value.split("\n")
        pad = " " * (len(m.group(1)) + 2)
        lines[i : block_end(lines, i)] = [head + " " + first] + [pad + r for r in rest]
    elif lines[i][m.end(3) + 1 :].strip() == "" and block_end(lines, i) > i + 1:
        lines[i : block_end(lines, i)] = [head + " " + value]  # a block value, replaced whole
    else:
        lines[i] = head + " " + value
    return "\n".join(lines)


def m_number(rng, text):
    spots = list(NUMBER.finditer(text))
    if not spots:
        return text
    s = rng.choice(spots)
    return text[: s.start()] + rng.choice(EXTREME_NUMBERS) + text[s.end() :]


def m_perturb(rng, text):
    """A number nudged within its likely range: most such files stay valid, so the run (and
    the checks behind the first refusal) see them."""
    spots = list(NUMBER.finditer(text))
    if not spots:
        return text
    s = rng.choice(spots)
    value = float(s.group(0)) * rng.uniform(0.7, 1.4) + rng.uniform(-0.05, 0.05)
    return text[: s.start()] + f"{value:.4g}" + text[s.end() :]


def m_name(rng, text):
    """An argument of a literal (`in_region(cube, goal_zone)`) or a `name:` value replaced by
    a name that does not exist, or by the name of another kind of thing."""
    spots = list(IDENT_IN_CALL.finditer(text))
    names = re.findall(r"name:\s*([A-Za-z_]\w*)", text)
    choices = ["nonexistent_thing", "cub", "", "left", "right", "robot", "floor", "_", "x" * 300]
    choices += names
    if spots and rng.random() < 0.6:
        s = rng.choice(spots)
        return text[: s.start(1)] + rng.choice(choices) + text[s.end(1) :]
    spots = list(re.finditer(r"(name:\s*)([A-Za-z_]\w*)", text))
    if not spots:
        return text
    s = rng.choice(spots)
    return text[: s.start(2)] + rng.choice(choices + ["'a b'", '"a\\0b"']) + text[s.end(2) :]


def m_unknown_key(rng, text):
    lines = text.split("\n")
    i = pick_key(rng, lines)
    if i is None:
        return text
    m = KEY_LINE.match(lines[i])
    pad = " " * (len(m.group(1)) + (len(m.group(2)) if m.group(2) else 0))
    key = rng.choice(["frobnicate", "positon", "Name", "name ", "<<", "? complex", "名前", "\"\""])
    lines.insert(block_end(lines, i), f"{pad}{key}: {new_value(rng)}")
    return "\n".join(lines)


def m_anchor_alias(rng, text):
    """An anchor on one value and its alias (or a merge key) at another key."""
    lines = text.split("\n")
    keys = [i for i in key_lines(lines) if lines[i].split(":", 1)[1].strip()]
    if len(keys) < 2:
        return text
    a, b = sorted(rng.sample(keys, 2))
    ha, va = lines[a].split(":", 1)
    lines[a] = f"{ha}: &anc {va.strip()}"
    hb, _ = lines[b].split(":", 1)
    if rng.random() < 0.3:
        pad = " " * (len(hb) - len(hb.lstrip(" -")))
        lines.insert(b, f"{pad}<<: *anc")
    else:
        lines[b] = f"{hb}: *anc"
    return "\n".join(lines)


def m_indent(rng, text):
    lines = text.split("\n")
    i = rng.randrange(len(lines))
    shift = rng.choice([-2, -1, 1, 2, 8])
    lines[i] = " " * max(0, shift) + lines[i][max(0, -shift) :]
    return "\n".join(lines)


# Byte-level: on the file's bytes (as surrogate-escaped text).
SPECIAL = [":", "{", "}", "[", "]", "&", "*", "!", "%", "|", ">", "#", "\t", "\r", "\x00", '"',
           "'", "\\", ",", "-", "?", "\n", " ", "\udcff", "\udcc3", "---\n", "...\n", "%YAML 1.1\n"]


def b_flip(rng, text):
    data = bytearray(text.encode("utf-8", "surrogateescape"))
    if not data:
        return text
    for _ in range(rng.choice([1, 1, 2, 8])):
        data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
    return data.decode("utf-8", "surrogateescape")


def b_insert(rng, text):
    pos = rng.randrange(len(text) + 1)
    what = "".join(rng.choice(SPECIAL) for _ in range(rng.choice([1, 1, 2, 5])))
    return text[:pos] + what + text[pos:]


def b_delete(rng, text):
    if not text:
        return text
    a = rng.randrange(len(text))
    return text[:a] + text[a + rng.choice([1, 1, 3, 20, 200]) :]


def b_truncate(rng, text):
    return text[: rng.randrange(len(text) + 1)]


def b_duplicate(rng, text):
    if not text:
        return text
    a = rng.randrange(len(text))
    b = min(len(text), a + rng.choice([1, 10, 100]))
    return text[:b] + text[a:b] + text[b:]


YAML_MUTATIONS = [
    (m_delete_block, 10), (m_duplicate_block, 8), (m_swap_siblings, 5), (m_set_value, 25),
    (m_number, 20), (m_perturb, 20), (m_name, 12), (m_unknown_key, 4), (m_anchor_alias, 5), (m_indent, 3),
    (b_flip, 3), (b_insert, 3), (b_delete, 2), (b_truncate, 2), (b_duplicate, 1),
]

# URDF: structure-aware edits on the parsed XML (ElementTree keeps elements and attributes in
# document order), then byte-level ones on the written text.

BAD_URDF_NUMBERS = ["nan", "inf", "-inf", "-1", "0", "-0", "1e309", "1e308", "heavy", "", "1 2",
                    "1e-320", "0x10", "1,5", "  ", "1 2 3 4", "nan nan nan", "-1 -1 -1", "1e6 1e6 1e6"]
JOINT_TYPES = ["hinge", "", "REVOLUTE", "floating", "planar", "fixed", "continuous", "prismatic",
               "revolute", "spherical"]
MESH_NAMES = ["package://nope/meshes/x.stl", "package://pabt_mesh_arm/meshes/missing.stl",
              "package://pabt_mesh_arm/../../../etc/passwd", "file:///nonexistent.stl",
              "meshes/missing.stl", "", "package://", "package:///x.stl", "/dev/null",
              "/dev/zero.stl", "package://pabt_mobile7/meshes/x.dae", "x.obj", "x.unknown"]


def elements(root):
    return [e for e in root.iter()]


def parent_map(root):
    return {c: p for p in root.iter() for c in p}


def u_delete_element(rng, root):
    parents = parent_map(root)
    if not parents:
        return
    child = rng.choice(list(parents))
    parents[child].remove(child)


def u_duplicate_element(rng, root):
    parents = parent_map(root)
    if not parents:
        return
    child = rng.choice(list(parents))
    p = parents[child]
    p.insert(list(p).index(child), ET.fromstring(ET.tostring(child)))


def u_attribute(rng, root):
    candidates = [e for e in elements(root) if e.attrib]
    if not candidates:
        return
    e = rng.choice(candidates)
    key = rng.choice(list(e.attrib))
    r = rng.random()
    if r < 0.25:
        del e.attrib[key]
    elif r < 0.75:
        e.attrib[key] = rng.choice(BAD_URDF_NUMBERS)
    else:
        e.attrib[key] = rng.choice(STRINGS).strip("\"'") + rng.choice(["", "_x", "\u00e9"])


def u_self_loop(rng, root):
    joints = root.findall("joint")
    if not joints:
        return
    j = rng.choice(joints)
    parent, child = j.find("parent"), j.find("child")
    if parent is None or child is None:
        return
    if rng.random() < 0.6:
        child.set("link", parent.get("link", ""))
    else:  # a loop through two joints: the first link's parent becomes a later child
        other = rng.choice(joints)
        if other.find("child") is not None:
            parent.set("link", other.find("child").get("link", ""))


def u_joint_type(rng, root):
    joints = root.findall("joint")
    if joints:
        rng.choice(joints).set("type", rng.choice(JOINT_TYPES))


def u_mesh(rng, root):
    geometries = root.findall(".//geometry")
    if not geometries:
        return
    g = rng.choice(geometries)
    for c in list(g):
        g.remove(c)
    ET.SubElement(g, "mesh", {"filename": rng.choice(MESH_NAMES),
                              "scale": rng.choice(["1 1 1", "0 0 0", "nan 1 1", "-1 1 1"])})


def u_unknown_link(rng, root):
    refs = root.findall(".//parent") + root.findall(".//child")
    if refs:
        rng.choice(refs).set("link", rng.choice(["nonexistent_link", "", "base_link ", "名前"]))


def u_limits(rng, root):
    limits = root.findall(".//limit")
    if not limits:
        return
    lim = rng.choice(limits)
    lo, hi = rng.choice([("1", "-1"), ("0", "0"), ("-1e308", "1e308"), ("nan", "1"), ("-inf", "inf")])
    lim.set("lower", lo)
    lim.set("upper", hi)
    if rng.random() < 0.3:
        lim.set(rng.choice(["effort", "velocity"]), rng.choice(BAD_URDF_NUMBERS))


def u_long_chain(rng, root):
    """A chain of links hung under the root: past kMaxRobotLinks, or deep enough to overflow a
    recursive walk."""
    links = root.findall("link")
    if not links:
        return
    n = rng.choice([20, 999, 1001, 5000, 15000])
    previous = links[0].get("name", "base_link")
    for k in range(n):
        ET.SubElement(root, "link", {"name": f"chain_{k}"})
        j = ET.SubElement(root, "joint", {"name": f"chain_j{k}", "type": "fixed"})
        ET.SubElement(j, "parent", {"link": previous})
        ET.SubElement(j, "child", {"link": f"chain_{k}"})
        previous = f"chain_{k}"


URDF_TREE_MUTATIONS = [
    (u_delete_element, 15), (u_duplicate_element, 12), (u_attribute, 30), (u_self_loop, 6),
    (u_joint_type, 6), (u_mesh, 8), (u_unknown_link, 6), (u_limits, 6), (u_long_chain, 3),
]
def t_duplicate_attribute(rng, text):
    """An attribute written twice in its tag (`<link name="a" name="b">`): ElementTree cannot
    hold that, so it is an edit of the written text."""
    spots = list(re.finditer(r'\s([a-z_]+)="([^"]*)"', text))
    if not spots:
        return text
    s = rng.choice(spots)
    twin = f' {s.group(1)}="{rng.choice([s.group(2), "other", "", "nan"])}"'
    return text[: s.end()] + twin + text[s.end() :]


def t_deep_nesting(rng, text):
    """Elements nested 10 to 30 000 deep inside a link: written as text, since ElementTree's
    writer recurses."""
    spots = list(re.finditer(r"<link\b[^>]*?(?<!/)>", text))
    if not spots:
        return text
    s = rng.choice(spots)
    n = rng.choice([10, 1000, 30000])
    tag = rng.choice(["visual", "collision", "x"])
    return text[: s.end()] + f"<{tag}>" * n + f"</{tag}>" * n + text[s.end() :]


URDF_BYTE_MUTATIONS = [(b_flip, 3), (b_insert, 3), (b_delete, 2), (b_truncate, 1), (b_duplicate, 1),
                       (m_number, 6), (t_duplicate_attribute, 4),
                       (t_deep_nesting, 2)]


def weighted(rng, table):
    fns, weights = zip(*table)
    return rng.choices(fns, weights=weights)[0]


def mutate_scenario(rng, text):
    applied = []
    for _ in range(rng.choice([1, 1, 1, 2, 2, 3])):
        fn = weighted(rng, YAML_MUTATIONS)
        text = fn(rng, text)
        applied.append(fn.__name__)
    return text, applied


def mutate_urdf(rng, text):
    applied = []
    try:
        root = ET.fromstring(text.encode("utf-8", "surrogateescape"))
    except ET.ParseError:
        root = None
    if root is not None and rng.random() < 0.85:
        for _ in range(rng.choice([1, 1, 2, 3])):
            fn = weighted(rng, URDF_TREE_MUTATIONS)
            fn(rng, root)
            applied.append(fn.__name__)
        text = ET.tostring(root, encoding="unicode")
    if not applied or rng.random() < 0.2:
        fn = weighted(rng, URDF_BYTE_MUTATIONS)
        text = fn(rng, text)
        applied.append(fn.__name__)
    return text, applied


# --------------------------------------------------------------------------------------------
# The oracle


@dataclass
class Call:
    argv: list
    returncode: int  # negative: killed by that signal; None: timed out
    stderr: str
    seconds: float  # wall
    cpu: float = 0.0  # user + system


SANITIZER = re.compile(r"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|"
                       r"runtime error:|ThreadSanitizer|MemorySanitizer")
EXCEPTION_TEXT = re.compile(r"std::|what\(\)|terminate called|Aborted|Segmentation fault")


def judge(call, files, allowed_codes):
    """The findings of one call, as (kind, detail) pairs; none means it kept the promise.
    `files` are the names a message may start with (the scenario as given, the URDF)."""
    found = []
    if call.returncode is None:
        return [("hang", f"stopped after {call.cpu:.1f} s of CPU, {call.seconds:.0f} s of wall time")]
    if call.returncode < 0:
        found.append(("signal", f"killed by signal {-call.returncode}"))
    elif call.returncode not in allowed_codes:
        found.append(("exit-code", f"exit code {call.returncode}"))
    if SANITIZER.search(call.stderr):
        found.append(("sanitizer", SANITIZER.search(call.stderr).group(0)))
    if EXCEPTION_TEXT.search(call.stderr):
        found.append(("exception-text", EXCEPTION_TEXT.search(call.stderr).group(0)))
    if call.returncode == 2:
        lines = call.stderr.rstrip("\n").split("\n")
        if len(lines) != 1 or not lines[0].strip():
            found.append(("not-one-line", f"{len(lines)} lines on standard error"))
        else:
            names = "|".join(re.escape(f) for f in files)
            if not re.match(rf"^(?:{names})(?::\d+(?::\d+)?)?: \S", lines[0]):
                found.append(("unlocated", "the message does not start with FILE:LINE:COL: "))
        if "pabt: error:" in call.stderr:
            found.append(("unlocated", "pabt: error: (an exception no loader turned into a message)"))
    return found


def run(argv, cpu_limit, env):
    """Runs one call. The bound of a hang is CPU time (RLIMIT_CPU, so a machine shared with
    other builds does not turn a slow call into a hang), with a wall bound of 10 times that
    for a call that blocks without computing."""

    def limit_cpu():
        resource.setrlimit(resource.RLIMIT_CPU, (int(cpu_limit), int(cpu_limit) + 2))

    start = time.monotonic()
    p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, env=env, start_new_session=True,
                         preexec_fn=limit_cpu)
    walled = []

    def kill():
        walled.append(True)
        os.killpg(p.pid, signal.SIGKILL)

    timer = threading.Timer(10 * cpu_limit, kill)
    timer.start()
    err = p.stderr.read().decode("utf-8", "replace")
    _, status, usage = os.wait4(p.pid, 0)
    timer.cancel()
    p.returncode = code = os.waitstatus_to_exitcode(status)
    p.stderr.close()
    cpu = usage.ru_utime + usage.ru_stime
    # SIGXCPU comes from the soft limit only; SIGKILL from the hard one or the wall bound.
    if walled or code == -signal.SIGXCPU or (code == -signal.SIGKILL and cpu >= cpu_limit):
        code = None
    return Call(argv, code, err, time.monotonic() - start, cpu)


# --------------------------------------------------------------------------------------------
# Cases


@dataclass
class Result:
    case: str
    origin: str
    mutations: list
    accepted: bool = False
    ran: bool = False
    run_code: object = None
    findings: list = field(default_factory=list)  # (kind, detail, call)
    message: str = ""


def check_files(result, scenario, urdf, opts, env):
    names = [str(scenario)] + ([str(urdf)] if urdf else [])
    v = run([opts.pabt, "validate", str(scenario)], opts.validate_timeout, env)
    for kind, detail in judge(v, names, {0, 2}):
        result.findings.append((kind, detail, v))
    result.accepted = v.returncode == 0
    result.message = v.stderr.strip().split("\n")[0][:300] if v.returncode == 2 else ""
    if result.accepted and opts.run_sample > 0 and opts.run_rng(result.case) < opts.run_sample:
        r = run([opts.pabt, "run", str(scenario), "--max-sim-time", str(opts.max_sim_time),
                 "--quiet"], opts.run_timeout, env)
        result.ran, result.run_code = True, r.returncode
        for kind, detail in judge(r, names, {0, 1, 2}):
            result.findings.append((kind, "run: " + detail, r))
        if r.returncode == 2:  # validate accepted what run refused: its checks differ
            result.findings.append(("run-refused-accepted", r.stderr.strip()[:300], r))


def guarded_case(make, index, inputs, opts, env):
    """A case whose mutation or bookkeeping raised is a finding of the checker, not the end of a
    long run."""
    try:
        return make(index, inputs, opts, env)
    except Exception as e:  # noqa: BLE001 - reported with the case, and the run goes on
        r = Result(f"{make.__name__[0]}{index:05d}", "?", [])
        r.findings.append(("checker-error", repr(e), Call(["mutation-check.py"], 0, repr(e), 0)))
        return r


def scenario_case(index, seeds, opts, env):
    rng = random.Random(f"{opts.seed}/scenario/{index}")
    seed = rng.choice(seeds)
    text, applied = mutate_scenario(rng, seed.text)
    case = f"s{index:05d}"
    folder = opts.work / case
    folder.mkdir(parents=True, exist_ok=True)
    scenario = folder / (Path(seed.origin).stem.replace(":", "_") + ".yaml")
    scenario.write_bytes(text.encode("utf-8", "surrogateescape"))
    result = Result(case, seed.origin, applied)
    check_files(result, scenario, "", opts, env)
    keep_or_remove(result, folder, opts)
    return result


def urdf_case(index, robots, opts, env):
    rng = random.Random(f"{opts.seed}/urdf/{index}")
    origin, urdf_text, hosts = rng.choice(robots)
    host = rng.choice(hosts)
    text, applied = mutate_urdf(rng, urdf_text)
    case = f"u{index:05d}"
    folder = opts.work / case
    folder.mkdir(parents=True, exist_ok=True)
    urdf = folder / Path(origin).name
    urdf.write_bytes(text.encode("utf-8", "surrogateescape"))
    scenario = folder / (Path(host.origin).stem + ".yaml")
    scenario.write_text(host.text.replace(host.urdf, str(urdf)))
    result = Result(case, f"{origin} in {host.origin}", applied)
    check_files(result, scenario, urdf, opts, env)
    keep_or_remove(result, folder, opts)
    return result


def keep_or_remove(result, folder, opts):
    if result.findings:
        (folder / "finding.txt").write_text(
            "".join(f"{k}: {d}\n  $ {' '.join(c.argv)}\n  exit {c.returncode}\n{c.stderr}\n"
                    for k, d, c in result.findings))
    else:
        shutil.rmtree(folder, ignore_errors=True)


# --------------------------------------------------------------------------------------------


def self_test():
    """The oracle and the mutators checked on their own (the CTest runs this first): a checker
    whose oracle passes everything would report 0 findings for ever."""
    ok = Call(["pabt"], 2, "s.yaml:3:9: mass: must be > 0, got -1\n", 0.1)
    cases = [
        (ok, []),
        (Call(["pabt"], 2, "s.yaml: cannot open scenario file\n", 0.1), []),
        (Call(["pabt"], 2, "/r.urdf:12: joint 'j': its child is its parent\n", 0.1), []),
        (Call(["pabt"], 0, "", 0.1), []),
        (Call(["pabt"], -11, "", 0.1), ["signal"]),
        (Call(["pabt"], -6, "terminate called after throwing std::length_error\n", 0.1),
         ["signal", "exception-text"]),
        (Call(["pabt"], 1, "", 0.1), ["exit-code"]),
        (Call(["pabt"], None, "", 10), ["hang"]),
        (run([sys.executable, "-c", "while True: pass"], 1, dict(os.environ)), ["hang"]),
        (Call(["pabt"], 2, "scene: robot.arm_start: 6 values given\n", 0.1), ["unlocated"]),
        (Call(["pabt"], 2, "pabt: error: std::bad_alloc\n", 0.1),
         ["exception-text", "unlocated", "unlocated"]),
        (Call(["pabt"], 2, "s.yaml:1:1: name: bad\nsecond line\n", 0.1), ["not-one-line"]),
        (Call(["pabt"], 2, "", 0.1), ["not-one-line"]),
        (Call(["pabt"], 2, "other.yaml:1:1: x\n", 0.1), ["unlocated"]),
        (Call(["pabt"], 2, "s.yaml:1:1: x\n==1==ERROR: AddressSanitizer: heap-use-after-free\n",
              0.1), ["sanitizer", "not-one-line"]),
        (Call(["pabt"], 2, "s.yaml:4:2: x: runtime error: signed integer overflow\n", 0.1),
         ["sanitizer"]),
    ]
    failed = 0
    for call, want in cases:
        got = sorted(k for k, _ in judge(call, ["s.yaml", "/r.urdf"], {0, 2}))
        if got != sorted(want):
            print(f"self-test: {call.returncode} {call.stderr!r}: want {want}, got {got}")
            failed += 1
    text = "name: t\nrobot:\n  urdf: robots/r.urdf\nobjects:\n  - name: cube\n    mass: 0.2\n"
    for index in range(200):
        a = mutate_scenario(random.Random(f"1/scenario/{index}"), text)
        b = mutate_scenario(random.Random(f"1/scenario/{index}"), text)
        if a != b:
            print(f"self-test: mutation {index} differs between two draws of the same seed")
            failed += 1
            break
    changed = sum(mutate_scenario(random.Random(i), text)[0] != text for i in range(200))
    if changed < 150:
        print(f"self-test: only {changed} of 200 mutations changed the file")
        failed += 1
    fixed = absolutise_scenario("robot:\n  urdf: robots/r.urdf\n  packages: {p: m}\n",
                                Path("/base"))
    if "urdf: /base/robots/r.urdf" not in fixed or "{p: /base/m}" not in fixed:
        print(f"self-test: relative paths not made absolute: {fixed!r}")
        failed += 1
    print(f"self-test: {len(cases) + 3 - failed} passed, {failed} failed")
    return 1 if failed else 0


# Inputs that are refused as shipped (the loader tests' bad files): used as seeds without
# asking validate first, which would cost a call each.
KNOWN_BAD = ("tests/executive/data/bad/", "tests/scenarios/data/")


def prepare_seeds(opts, source, env):
    seeds = []
    for path in scenario_origins(source):
        text = read_text(path)
        if "${" in text:  # a template the tests fill in
            continue
        seeds.append(Seed(str(path.relative_to(source)), absolutise_scenario(text, path.parent)))
    gen = opts.work / "generated"
    gen.mkdir(parents=True, exist_ok=True)
    if opts.generated > 0:
        families = subprocess.run([opts.pabt, "generate", "scene", "--list-families"],
                                  capture_output=True, text=True, check=True).stdout.split("\n")
        for family in [f.split("\t")[0] for f in families if f.strip()]:
            for s in range(1, opts.generated + 1):
                out = gen / f"{family}-{s}.yaml"
                subprocess.run([opts.pabt, "generate", "scene", "--family", family, "--seed",
                                str(s), "-o", str(out)], check=True, capture_output=True)
                seeds.append(Seed(f"generated:{family}-{s}", absolutise_scenario(read_text(out), gen)))

    def check(seed):
        m = re.search(r"^\s*urdf\s*:\s*(/\S+)", seed.text, re.M)
        seed.urdf = m.group(1) if m else ""
        if seed.origin.startswith(KNOWN_BAD):
            return
        folder = Path(tempfile.mkdtemp(dir=opts.work))
        f = folder / "seed.yaml"
        f.write_bytes(seed.text.encode("utf-8", "surrogateescape"))
        seed.accepted = run([opts.pabt, "validate", str(f)], 60, env).returncode == 0
        shutil.rmtree(folder)

    with concurrent.futures.ThreadPoolExecutor(opts.jobs) as pool:
        list(pool.map(check, seeds))
    return seeds


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pabt", help="the pabt program")
    ap.add_argument("--self-test", action="store_true",
                    help="check the oracle and the mutators, then go on only if --pabt is given")
    ap.add_argument("--source", default=str(Path(__file__).resolve().parent.parent),
                    help="the source tree (default: this script's)")
    ap.add_argument("--scenarios", type=int, default=1000, help="mutated scenario files")
    ap.add_argument("--urdfs", type=int, default=100, help="mutated URDFs")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--generated", type=int, default=1,
                    help="generated scenes per family among the inputs (pabt generate scene)")
    ap.add_argument("--run-sample", type=float, default=1.0,
                    help="fraction of accepted files also given to pabt run (0 .. 1)")
    ap.add_argument("--max-sim-time", type=float, default=20)
    ap.add_argument("--validate-timeout", type=float, default=10,
                    help="CPU seconds a validate call may take (a hang past them; wall: 10 times)")
    ap.add_argument("--run-timeout", type=float, default=120, help="the same for a run call")
    ap.add_argument("-j", "--jobs", type=int, default=2)
    ap.add_argument("--work", help="folder for the cases (default: a temporary one, removed); "
                    "a case with a finding is kept there")
    ap.add_argument("--out", help="write one JSON line per finding here")
    ap.add_argument("-q", "--quiet", action="store_true")
    opts = ap.parse_args()
    if opts.self_test:
        if self_test() != 0:
            return 1
        if not opts.pabt:
            return 0
    if not opts.pabt:
        ap.error("--pabt is required")
    opts.pabt = str(Path(opts.pabt).resolve())
    source = Path(opts.source).resolve()
    temporary = opts.work is None
    opts.work = Path(opts.work or tempfile.mkdtemp(prefix="pabt-mutation-")).resolve()
    opts.work.mkdir(parents=True, exist_ok=True)
    opts.run_rng = lambda case: random.Random(f"{opts.seed}/run/{case}").random()
    env = dict(os.environ)
    lsan = source / "fuzz" / "lsan.supp"
    env.setdefault("ASAN_OPTIONS", "detect_leaks=1:abort_on_error=1:halt_on_error=1")
    # print_suppressions=0: the statistics of a suppressed leak (urdfdom's cycle) are not a report.
    env.setdefault("LSAN_OPTIONS", f"suppressions={lsan}:print_suppressions=0")
    env.setdefault("UBSAN_OPTIONS", "print_stacktrace=1:halt_on_error=1")
    # The self-collision cache of a thousand mutated robots belongs to the run, not to $HOME.
    env.setdefault("PABT_CACHE_DIR", str(opts.work / "cache"))

    start = time.monotonic()
    seeds = prepare_seeds(opts, source, env)
    good = [s for s in seeds if s.accepted]
    # Good seeds three times as often: their mutations reach past the first refusal.
    pool_scenarios = good * 3 + [s for s in seeds if not s.accepted]
    robots = []
    for path in urdf_origins(source):
        hosts = [s for s in good if s.urdf == str(path.resolve())]
        if hosts:
            robots.append((str(path.relative_to(source)),
                           absolutise_urdf(read_text(path), path.parent), hosts))
    if not opts.quiet:
        print(f"inputs: {len(seeds)} scenarios ({len(good)} valid), {len(robots)} robots "
              f"({', '.join(r[0] for r in robots)})", flush=True)

    results = []
    with concurrent.futures.ThreadPoolExecutor(opts.jobs) as pool:
        futures = [pool.submit(guarded_case, scenario_case, i, pool_scenarios, opts, env)
                   for i in range(opts.scenarios)]
        futures += [pool.submit(guarded_case, urdf_case, i, robots, opts, env) for i in range(opts.urdfs)]
        for n, f in enumerate(futures, 1):
            results.append(f.result())
            if not opts.quiet and n % 500 == 0:
                bad = sum(1 for r in results if r.findings)
                print(f"  {n}/{len(futures)} cases, {bad} with findings, "
                      f"{time.monotonic() - start:.0f} s", flush=True)

    findings = [(r, k, d, c) for r in results for k, d, c in r.findings]
    if opts.out:
        with open(opts.out, "w") as out:
            for r, k, d, c in findings:
                out.write(json.dumps({"case": r.case, "origin": r.origin, "mutations": r.mutations,
                                      "kind": k, "detail": d, "argv": c.argv,
                                      "exit": c.returncode, "stderr": c.stderr[:2000]}) + "\n")
    for kind in ("scenario", "urdf"):
        rs = [r for r in results if r.case[0] == kind[0]]
        print(f"{kind}s: {len(rs)} mutated, {sum(r.accepted for r in rs)} accepted by validate, "
              f"{sum(r.ran for r in rs)} run ("
              + ", ".join(f"exit {c}: {sum(1 for r in rs if r.ran and r.run_code == c)}"
                          for c in (0, 1, 2)) + f"), {sum(1 for r in rs if r.findings)} with findings")
    kinds = {}
    for r, k, d, c in findings:
        kinds.setdefault(k, []).append(r)
    for k, rs in sorted(kinds.items()):
        print(f"  {k}: {len(rs)} (first: {rs[0].case} {rs[0].origin} {rs[0].mutations})")
    for r, k, d, c in findings[:20]:
        print(f"{r.case} [{k}] {d}\n    {' '.join(c.argv)}\n    {c.stderr.strip()[:400]}")
    print(f"{len(results)} cases, {len(findings)} findings, {time.monotonic() - start:.0f} s, "
          f"seed {opts.seed}")
    if temporary and not findings:
        shutil.rmtree(opts.work, ignore_errors=True)
    elif findings:
        print(f"the cases with findings are kept in {opts.work}")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
