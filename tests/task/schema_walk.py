#!/usr/bin/env python3
"""Walks every key of the hybrid task schema (issue 14, "check and run agree on every key").

For each key the schema allows, the README's cylinder task (or the example of the key's scene)
gets that key with a value no key
takes (a string where the key wants a number, a list, a mapping or one of its names), and both
`taskframe check` and `taskframe run` must refuse the file with exit 2 and the same
`FILE:LINE:COL: error:` line, pointing at the line of that value: the key is read by both
commands (none is parsed and ignored, none is accepted by one and refused by the other).

Usage: schema_walk.py TASKFRAME_BINARY SOURCE_DIR
"""
import json
import os
import re
import subprocess
import sys
import tempfile

import yaml

BAD = "not_a_value_of_any_key"
AXES = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z", "f_x", "f_y", "f_z", "m_x", "m_y", "m_z"}


def resolve(schema, root):
    """The schema a `$ref` names (local `#/$defs/...` references only)."""
    while "$ref" in schema:
        node = root
        for part in schema["$ref"].lstrip("#/").split("/"):
            node = node[part]
        schema = node
    return schema


def leaf_paths(schema, root, path=(), context=None):
    """(path, subschema, context) for every key the schema names; list items are the index 0;
    `context` is the oneOf branch a key comes from (a fault type), or None. Recursive references
    (conditions inside conditions) are followed to a depth of 6 keys."""
    schema = resolve(schema, root)
    if len(path) > 6:
        return []
    out = []
    for key, sub in schema.get("properties", {}).items():
        out.append((path + (key,), resolve(sub, root), context))
        out.extend(leaf_paths(sub, root, path + (key,), context))
    if "items" in schema and isinstance(schema["items"], dict):
        out.extend(leaf_paths(schema["items"], root, path + (0,), context))
    for branch in schema.get("oneOf", []) + schema.get("anyOf", []):
        branch = resolve(branch, root)
        out.extend(leaf_paths(branch, root, path, branch if "properties" in branch else context))
    return out


def sample(sub):
    """A valid value for a key of a oneOf branch (to complete an item around the walked key)."""
    if "const" in sub:
        return sub["const"]
    if sub.get("type") == "integer":
        return 1
    if sub.get("type") == "array":
        return [0.01] * sub.get("minItems", 1)
    return 0.01


def accepts_string(sub):
    """Whether BAD would be a valid value of this key (then it cannot be refused for its value)."""
    if sub.get("type") == "string" and "enum" not in sub and "const" not in sub:
        return True
    return any(accepts_string(b) for b in sub.get("oneOf", []) + sub.get("anyOf", []))


def put(doc, path, value):
    """Sets doc[path] = value, creating mappings (and one-element lists for indices) on the way."""
    node = doc
    for i, key in enumerate(path[:-1]):
        nxt = path[i + 1]
        if isinstance(key, int):
            while len(node) <= key:
                node.append({} if not isinstance(nxt, int) else [])
            if not isinstance(node[key], (dict, list)):
                node[key] = {}
            node = node[key]
            continue
        if key not in node or not isinstance(node[key], (dict, list)):
            node[key] = [] if isinstance(nxt, int) else {}
        node = node[key]
    last = path[-1]
    if isinstance(last, int):
        while len(node) <= last:
            node.append(None)
    node[last] = value


def walk(exe, source, tmp, base, path, context, schema, alone):
    """Writes the base task with BAD at `path` and runs check and run on it; returns what is
    wrong ("" when both refuse it alike, at BAD's line)."""
    doc = json.loads(json.dumps(base))
    if alone:
        # Every mapping from the third level down to the key's own holds the key's line alone.
        for depth in range(max(1, min(3, len(path) - 1)), len(path)):
            put(doc, path[:depth], [] if isinstance(path[depth], int) else {})
    # A list item that is a oneOf branch (a fault of one type): its required keys, valid, around
    # the walked key.
    last_index = max((i for i, p in enumerate(path) if isinstance(p, int)), default=-1)
    if context and 0 <= last_index < len(path) - 1 and path[last_index + 1] in context["properties"]:
        item = path[: last_index + 1]
        put(doc, item, {})
        for k in context.get("required", []):
            put(doc, item + (k,), sample(resolve(context["properties"][k], schema)))
    put(doc, path, BAD)
    file = os.path.join(tmp, "walk.yaml")
    text = yaml.safe_dump(doc, sort_keys=False)
    # The robot path is relative to the task file's folder.
    text = text.replace("robot: robots/", "robot: " + os.path.join(source, "tasks", "robots") + "/")
    open(file, "w").write(text)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if BAD in l)
    check = subprocess.run([exe, "check", file], capture_output=True, text=True)
    run = subprocess.run([exe, "run", file, "--quiet", "--no-report", "--out",
                          os.path.join(tmp, "out")], capture_output=True, text=True)
    where = re.search(re.escape(file) + r":(\d+):(\d+): error:", check.stderr)
    if check.returncode != 2 or run.returncode != 2:
        return f"check exit {check.returncode}, run exit {run.returncode}"
    if check.stderr.strip() != run.stderr.strip():
        return f"check and run disagree:\n  {check.stderr.strip()}\n  {run.stderr.strip()}"
    if not where:
        return f"no FILE:LINE:COL: error: {check.stderr.strip()}"
    at = int(where.group(1))
    if at == line:
        return ""
    # Refused for its context (a mapping that takes one key, two constraints on one axis): the
    # error must point at a line that encloses the key, inside its top-level section.
    section = next(i for i, l in enumerate(text.splitlines(), 1) if l.startswith(str(path[0]) + ":"))
    if section <= at < line:
        return "context"
    return f"the error is at line {at}, not at the key's line {line} or above it: {check.stderr.strip()}"


def main():
    exe, source = sys.argv[1], os.path.abspath(sys.argv[2])
    schema = json.load(open(os.path.join(source, "schema", "hybrid.schema.json")))
    def task(name):
        return yaml.safe_load(open(os.path.join(source, "tasks", name)))

    # Each key in a task where it belongs: the README's cylinder task, or the example of the
    # scene or section the key is part of (a crank key in a crank task).
    bases = {("scene", "hole"): task("peg_in_hole.yaml"), ("scene", "crank"): task("turn_crank.yaml"),
             ("faults",): task("cylinder_faults.yaml")}
    default = task("cylinder_slide.yaml")
    seen, failures, walked, in_context = set(), [], 0, 0
    with tempfile.TemporaryDirectory() as tmp:
        for path, sub, context in leaf_paths(schema, schema):
            key = (path, json.dumps(context, sort_keys=True) if context else "")
            if key in seen or path[0] in ("kind",) or accepts_string(sub):
                continue
            # The twelve axis quantities share their sub-schemas (references, conditions): below
            # an axis key, one twist axis (v_z) and one wrench axis (f_z) stand for all.
            if any(p in AXES and p not in ("v_z", "f_z") for p in path[:-1]):
                continue
            seen.add(key)
            walked += 1
            name = ".".join(str(p) for p in path)
            # First in the cylinder task as it is; then, for mappings that take exactly one key
            # (a condition, a reference function), with the key's mapping holding it alone.
            base = next((b for k, b in bases.items() if path[: len(k)] == k), default)
            problem = walk(exe, source, tmp, base, path, context, schema, False)
            if problem:
                problem = walk(exe, source, tmp, base, path, context, schema, True) or problem
            if problem == "context":
                in_context += 1
            elif problem:
                failures.append(f"{name}: {problem}")
    print(f"{walked} keys walked: {walked - in_context - len(failures)} refused at their own line, "
          f"{in_context} for their context (at an enclosing line), {len(failures)} failures")
    for f in failures:
        print("  " + f)
    sys.exit(1 if failures or walked < 50 else 0)


if __name__ == "__main__":
    main()
