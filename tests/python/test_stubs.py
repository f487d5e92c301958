"""The .pyi stubs cover the API, with its defaults; every public name is documented."""
import ast
import inspect
import pathlib

import mtmr

STUB = ast.parse((pathlib.Path(mtmr.__file__).parent / "__init__.pyi").read_text())
STUB_NAMES = {n.name for n in STUB.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}


def stub_function(name):
    return next(n for n in STUB.body if isinstance(n, ast.FunctionDef) and n.name == name)


def test_every_public_name_has_a_stub_and_a_docstring():
    for name in mtmr.__all__:
        assert name in STUB_NAMES, name
        assert inspect.getdoc(getattr(mtmr, name)), name
    assert (pathlib.Path(mtmr.__file__).parent / "py.typed").exists()


def test_stub_signatures_have_the_runtime_parameters_and_defaults():
    for name in mtmr.__all__:
        obj = getattr(mtmr, name)
        if not inspect.isfunction(obj):
            continue
        runtime = inspect.signature(obj).parameters
        f = stub_function(name)
        args = f.args.args + f.args.kwonlyargs
        assert [a.arg for a in args] == list(runtime), name
        defaults = dict(zip([a.arg for a in f.args.args][::-1], f.args.defaults[::-1]))
        defaults.update({a.arg: d for a, d in zip(f.args.kwonlyargs, f.args.kw_defaults) if d is not None})
        for arg, node in defaults.items():
            if isinstance(node, ast.Constant) or isinstance(node, (ast.Tuple, ast.UnaryOp)):
                assert ast.literal_eval(node) == runtime[arg].default, (name, arg)


def test_scenario_methods_in_the_stub_exist():
    scenario = next(n for n in STUB.body if isinstance(n, ast.ClassDef) and n.name == "Scenario")
    for item in scenario.body:
        if isinstance(item, ast.FunctionDef):
            assert hasattr(mtmr.Scenario, item.name), item.name


def test_scenario_and_task_members_are_documented():
    for cls in (mtmr.Scenario, mtmr.Task):
        stub = next(n for n in STUB.body if isinstance(n, ast.ClassDef) and n.name == cls.__name__)
        for item in stub.body:
            if isinstance(item, ast.FunctionDef) and not item.name.startswith("_"):
                assert inspect.getdoc(getattr(cls, item.name)), (cls.__name__, item.name)
