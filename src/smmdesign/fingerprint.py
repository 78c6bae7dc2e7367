"""Code fingerprints: a hash of the package sources a result depends on.

Snakemake's own `code` trigger only sees a rule's ten-line script, not the package it calls. The
fingerprint of an entry module is a hash of every `smmdesign` module it can import, directly or
through other modules (the static closure of its `import` statements, found with `ast`, lazy
imports inside functions included), plus the robot descriptions (`*.urdf`, `*.srdf`) beside
them. Rules carry it as a param, and design caches record it: editing the Filter changes the
fingerprint of everything that scores a design and of nothing else.
"""

from __future__ import annotations

import ast
import hashlib
from functools import cache
from pathlib import Path

PACKAGE = "smmdesign"
_DATA_SUFFIXES = (".urdf", ".srdf")  # data files read by the code beside them


def package_root() -> Path:
    """The folder of the installed `smmdesign` package."""
    return Path(__file__).resolve().parent


def _module_file(root: Path, name: str) -> Path | None:
    """Source file of module `name` (dotted, starting with the package) under `root`."""
    parts = name.split(".")[1:]
    base = root.joinpath(*parts)
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    return None


class _Module:
    """The imports of one module: what it imports whole, and where its names come from."""

    def __init__(self, root: Path, name: str, path: Path) -> None:
        tree = ast.parse(path.read_bytes(), filename=str(path))
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        self.whole: set[str] = set()  # modules imported (or named) as a whole
        self.names: dict[str, set[tuple[str, str]]] = {}  # own name -> {(module, its name)}
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                self.whole.update(alias.name for alias in node.names)
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                    base = ".".join(anchor + ([node.module] if node.module else []))
                for alias in node.names:
                    own = alias.asname or alias.name
                    if _module_file(root, f"{base}.{alias.name}"):  # a submodule
                        self.whole.add(f"{base}.{alias.name}")
                    else:
                        self.names.setdefault(own, set()).add((base, alias.name))

    def needs(self, name: str | None) -> set[tuple[str, str | None]]:
        """(module, name or None for all of it) that using `name` of this module needs."""
        out: set[tuple[str, str | None]] = set()
        if name is not None and name in self.names and name != "*":
            out.update(self.names[name])
            return out
        out.update((m, None) for m in self.whole)  # the module's own code uses anything
        for pairs in self.names.values():
            out.update(pairs)
        return out


@cache
def _parsed(root: Path, name: str, path: Path, mtime_ns: int, size: int) -> _Module:
    """The imports of a module file, parsed once per version of the file."""
    return _Module(root, name, path)


def _with_parents(name: str) -> list[str]:
    """`a.b.c` -> [`a`, `a.b`]: importing a module runs its packages' __init__ first."""
    parts = name.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts))]


def closure(*entries: str, root: Path | None = None) -> list[str]:
    """Every `smmdesign` module whose code the entry modules can run, sorted.

    A module imported whole is followed through all its imports; `from pkg import name` only
    through the module that `pkg` takes `name` from (a package's __init__ re-exporting many
    submodules does not pull them all in). Parent packages are included, not followed.
    """
    root = package_root() if root is None else root
    seen: set[tuple[str, str | None]] = set()
    files: set[str] = set()
    parsed: dict[str, _Module] = {}
    todo: list[tuple[str, str | None]] = [(e, None) for e in entries]
    while todo:
        item = todo.pop()
        module, name = item
        if item in seen or module.split(".")[0] != PACKAGE:
            continue
        seen.add(item)
        path = _module_file(root, module)
        if path is None:
            if not files:
                raise ModuleNotFoundError(f"no module {module!r} under {root}")
            continue
        files.add(module)
        files.update(_with_parents(module))
        if module not in parsed:
            st = path.stat()
            parsed[module] = _parsed(root, module, path, st.st_mtime_ns, st.st_size)
        todo.extend(parsed[module].needs(name))
    return sorted(files)


@cache
def _fingerprint(entries: tuple[str, ...], root: Path) -> str:
    h = hashlib.sha256()
    folders: set[Path] = set()
    for name in closure(*entries, root=root):
        path = _module_file(root, name)
        assert path is not None
        folders.add(path.parent)
        h.update(name.encode() + b"\0" + path.read_bytes() + b"\0")
    for folder in sorted(folders):
        for data in sorted(p for p in folder.iterdir() if p.suffix in _DATA_SUFFIXES):
            h.update(str(data.relative_to(root)).encode() + b"\0" + data.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def code_fingerprint(*entries: str, root: str | Path | None = None) -> str:
    """A 16-hex-digit hash of the sources (and URDFs) that the entry modules depend on.

    Args:
        entries: Dotted module names, e.g. `"smmdesign.study.tasks"`.
        root: The package folder to read (default: the installed package).
    """
    return _fingerprint(tuple(sorted(entries)),
                        package_root() if root is None else Path(root).resolve())
