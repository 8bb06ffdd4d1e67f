"""YAML files: parsed safely, with duplicate keys reported, every failure an InputError naming the file.

Safe loading only (no Python tags: a file is data, never code). Before anything is built from
it, a file is refused, in one line naming the file, when it

- is larger than :data:`MAX_BYTES` (read no further than that);
- nests deeper than :data:`MAX_DEPTH` levels;
- contains an alias inside its own anchor (a recursive structure);
- expands, through its aliases, to more than :data:`MAX_NODES` values: the "billion laughs"
  bomb (nine levels of ten aliases each) is a file of a few hundred bytes that stands for 10^9
  strings; walking it would take the machine's memory. The expanded size is counted over the
  node graph with each shared node counted once per use, in time linear in the file.

>>> import tempfile
>>> p = Path(tempfile.mkdtemp()) / "a.yaml"
>>> _ = p.write_text("a: &x [1, 2]\\nb: *x\\n")
>>> read_yaml(p, "a.yaml")
{'a': [1, 2], 'b': [1, 2]}
"""

from __future__ import annotations

from pathlib import Path

import yaml

from shaftfem.model import InputError, Problem

MAX_BYTES = 8 * 2**20  # a load-case or geometry file (the shipped ones are under 10 kB)
MAX_NODES = 1_000_000  # values once every alias is expanded (the largest shipped file: under 2 000)
MAX_DEPTH = 64  # nesting levels (the shipped files: 7)

_Base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml's parser when PyYAML has it: 10x faster


class _UniqueKeyLoader(_Base):
    """SafeLoader that records duplicate mapping keys instead of silently keeping the last."""

    duplicates: list


def _construct_mapping(loader, node, deep=False):
    seen = set()
    for k, _ in node.value:
        key = loader.construct_object(k, deep=deep)
        try:
            dup = key in seen
            seen.add(key)
        except TypeError:  # an unhashable key: the base constructor says so
            continue
        if dup and k.tag != "tag:yaml.org,2002:merge":
            loader.duplicates.append((key, k.start_mark.line + 1))
    return yaml.SafeLoader.construct_mapping(loader, node, deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _children(node) -> list:
    if isinstance(node, yaml.MappingNode):
        return [n for kv in node.value for n in kv]
    if isinstance(node, yaml.SequenceNode):
        return node.value
    return ()


def node_problem(root) -> str | None:
    """Why a composed YAML node graph must not be built (module doc), or None. Iterative: a
    deep file does not exhaust Python's recursion.

    >>> node_problem(yaml.compose("a: [1, [2, 3]]"))
    >>> bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\\n" + "".join(
    ...     f"{c}: &{c} [{', '.join(['*' + p] * 10)}]\\n" for p, c in zip("abcdefgh", "bcdefghi"))
    >>> node_problem(yaml.compose(bomb))
    'line 6: its aliases expand to more than 1000000 values (an alias bomb?)'
    """
    size: dict[int, int] = {}  # id(node) -> values it stands for, aliases expanded (done)
    open_: set[int] = set()  # on the current path
    stack = [(root, 0, None)]
    while stack:
        node, depth, kids = stack.pop()
        key = id(node)
        if kids is not None:  # leaving: its children are done
            n = 1 + sum(size[id(c)] for c in kids)
            if n > MAX_NODES:
                return (
                    f"line {node.start_mark.line + 1}: its aliases expand to more than {MAX_NODES} values "
                    f"(an alias bomb?)"
                )
            size[key] = n
            open_.discard(key)
            continue
        if key in size:
            continue
        if depth > MAX_DEPTH:
            return f"line {node.start_mark.line + 1}: nested deeper than {MAX_DEPTH} levels"
        kids = _children(node)
        open_.add(key)
        stack.append((node, depth, kids))
        for c in kids:
            if id(c) in open_:
                return f"line {c.start_mark.line + 1}: an alias refers to a structure that contains it (recursive)"
            if id(c) not in size:
                stack.append((c, depth + 1, None))
    return None


def read_yaml(path: Path, label: str):
    """Parse a YAML file into plain data; raise InputError for I/O, size, syntax, nesting,
    aliases, empty files and duplicate keys (module doc)."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_BYTES + 1)
    except OSError as e:
        raise InputError([Problem(label, "", f"cannot read file ({e.strerror})")]) from None
    if len(raw) > MAX_BYTES:
        raise InputError(
            [
                Problem(
                    label,
                    "",
                    f"the file is larger than {MAX_BYTES // 2**20} MB, the most a "
                    f"load-case or geometry file may be (a logged time series goes "
                    f"into a CSV file: duty.series)",
                )
            ]
        )
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise InputError([Problem(label, "", f"not UTF-8 text (byte {e.start})")]) from None
    loader = _UniqueKeyLoader(text)
    loader.duplicates = []
    try:
        node = loader.get_single_node()
        why = node_problem(node) if node is not None else None
        if why:
            raise InputError([Problem(label, "", f"refused: {why}")])
        data = loader.construct_document(node) if node is not None else None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        what = getattr(e, "problem", None) or str(e).splitlines()[0]
        kind = "YAML error" if isinstance(e, yaml.constructor.ConstructorError) else "YAML syntax error"
        raise InputError([Problem(label, "", f"{kind}: {where}{what}")]) from None
    except (ValueError, OverflowError, RecursionError, MemoryError) as e:
        # e.g. an integer of more digits than Python converts (ValueError)
        raise InputError([Problem(label, "", f"cannot read a value: {str(e).splitlines()[0][:120]}")]) from None
    finally:
        loader.dispose()
    if data is None:
        raise InputError([Problem(label, "", "the file is empty")])
    if loader.duplicates:
        raise InputError([Problem(label, "", f"duplicate key '{k}' (line {ln})") for k, ln in loader.duplicates])
    return data
