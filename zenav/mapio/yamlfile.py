"""One YAML file read as text and parsed, every failure a single line that names what to fix.

Map YAMLs and scenario files share it: a file that is missing, unreadable, not UTF-8, not YAML
or nested past the parser's depth becomes a :class:`YamlFileError`, which each reader turns into
its own error type.
"""

from __future__ import annotations

from pathlib import Path

import yaml


class YamlFileError(Exception):
    """Why a YAML file could not be read: the field (``file`` or ``yaml``), problem and fix."""

    def __init__(self, field: str, problem: str, fix: str) -> None:
        self.field, self.problem, self.fix = field, problem, fix
        super().__init__(f"{field}: {problem}; {fix}")


def _syntax_problem(exc: yaml.YAMLError) -> str:
    """``syntax error at line L, column C: problem``, one line where PyYAML writes several."""
    if isinstance(exc, yaml.reader.ReaderError):
        return f"character #x{exc.character:04x} at offset {exc.position} is not allowed in YAML"
    mark = getattr(exc, "problem_mark", None)
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
    problem = getattr(exc, "problem", None) or "invalid YAML"
    kind = "error" if isinstance(exc, yaml.constructor.ConstructorError) else "syntax error"
    return " ".join(f"{kind}{where}: {problem}".split())


class _UniqueKeys(yaml.SafeLoader):
    """PyYAML's safe loader, refusing a mapping that gives a key twice (it keeps the last one
    silently: a second ``goal:`` would replace the first without a word)."""


def _unique_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode) -> dict[object, object]:
    seen: set[object] = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, str | int | float | bool):
            continue  # a list or a mapping as a key: PyYAML's own error follows
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f"the key {key!r} is given twice", key_node.start_mark
            )
        seen.add(key)
    return loader.construct_mapping(node, deep=True)


_UniqueKeys.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _unique_mapping)


def load_yaml_file(path: Path) -> object:
    """The YAML document in ``path`` (UTF-8), or :class:`YamlFileError`."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise YamlFileError("file", f"not found ({path.resolve()})", "check the path") from None
    except OSError as exc:
        raise YamlFileError(
            "file", f"cannot be read ({exc.strerror or exc})", "check the file"
        ) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise YamlFileError(
            "file",
            f"is not UTF-8 text (byte 0x{data[exc.start]:02x} at offset {exc.start})",
            "save it as UTF-8 YAML",
        ) from None
    try:
        return yaml.load(text, Loader=_UniqueKeys)
    except yaml.YAMLError as exc:
        raise YamlFileError("yaml", _syntax_problem(exc), "fix the YAML") from None
    except RecursionError:
        raise YamlFileError("yaml", "nested too deeply to parse", "fix the YAML") from None
    except ValueError:  # PyYAML's int() of more than 4300 digits
        raise YamlFileError("yaml", "a number has too many digits to read", "fix it") from None
