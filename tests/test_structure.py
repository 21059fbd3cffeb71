"""The layout rules of the package (issue 9), as tests: they hold for every module added later.

`tools/check_structure.py` checks function lengths, function-level imports and import cycles
(`make lint` runs it too); here it is run on the source tree and on a planted violation, and
every module of the package is checked to have its own test file.
"""

import importlib.util
import pathlib
import textwrap

ROOT = pathlib.Path(__file__).resolve().parent.parent
SRC = ROOT / "src" / "symmetric3rpr"


def _checker():
    spec = importlib.util.spec_from_file_location("check_structure", ROOT / "tools" / "check_structure.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_module_has_its_test_file():
    """tests/test_<module>.py for each module (a package's modules: test_<package>_<module>.py)."""
    tests = {p.stem for p in (ROOT / "tests").glob("test_*.py")}
    missing = []
    for path in sorted(SRC.rglob("*.py")):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            continue  # a package's __init__ re-exports; its modules have their files
        name = "test_" + "_".join(p.lstrip("_") for p in parts)
        if name not in tests:
            missing.append(f"{path.relative_to(ROOT)} has no tests/{name}.py")
    assert not missing, missing


def test_the_structure_checker_passes_on_the_package_and_catches_a_violation(tmp_path):
    checker = _checker()
    assert checker.check(SRC.parent) == []
    bad = tmp_path / "src" / "pkg"
    bad.mkdir(parents=True)
    (bad / "__init__.py").write_text("")
    (bad / "a.py").write_text("from . import b\n")
    body = "".join(f"    x{i} = {i}\n" for i in range(85))
    (bad / "b.py").write_text(
        textwrap.dedent("""\
        def f():
            from . import a
            return a
        """)
        + "\n\ndef long():\n"
        + body
    )
    found = "\n".join(checker.check(bad.parent))
    assert "long" in found and "import" in found and "cycle" in found.lower()


def _plant(tmp_path, files):
    pkg = tmp_path / "src" / "pkg"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text("from . import coordinates, kinematics\n")
    for name, text in files.items():
        (pkg / f"{name}.py").write_text(textwrap.dedent(text))
    return pkg.parent


def test_the_checker_catches_an_upward_import(tmp_path):
    checker = _checker()
    src = _plant(
        tmp_path,
        {
            "coordinates": "from .kinematics import Manipulator\n",
            "kinematics": "class Manipulator:\n    pass\n",
        },
    )
    found = checker.check(src)
    assert (
        len(found) == 1
        and "higher layer" in found[0]
        and "pkg.coordinates imports pkg.kinematics" in found[0]
    )
    # downwards is fine, and so is the package facade importing everything
    ok = _plant(tmp_path / "ok", {"coordinates": "X = 1\n", "kinematics": "from .coordinates import X\n"})
    assert checker.check(ok) == []


def test_the_checker_catches_an_imported_private_name(tmp_path):
    checker = _checker()
    src = _plant(
        tmp_path,
        {
            "coordinates": "def _helper():\n    return 1\n\n\nclass M:\n    def _secret(self):\n        return 2\n",
            "kinematics": """\
            from . import coordinates
            from .coordinates import M, _helper


            def f(m):
                return _helper() + coordinates._helper() + m._secret() + M()._own()


            class N:
                def _own(self):
                    return self._own
            """,
        },
    )
    found = "\n".join(checker.check(src))
    assert found.count("a private name of another module") == 3, found
    for name in ("pkg.coordinates._helper", "pkg.coordinates._secret"):
        assert name in found
    assert "_own" not in found  # a module's own private names are its own


def test_the_checker_wants_every_module_in_the_layer_table_and_allows_only_the_listed_privates(tmp_path):
    checker = _checker()
    src = _plant(tmp_path, {"coordinates": "X = 1\n", "kinematics": "Y = 2\n", "novelty": "Z = 3\n"})
    assert any("pkg.novelty is not in the layer table" in p for p in checker.check(src))
    # the allow-list names exact imports of the cells' files (helper jointcells removes them)
    assert all(mod in {"cells", "_cell_curves"} for mod, _ in checker.ALLOWED_PRIVATE)
