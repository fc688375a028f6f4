"""tools/lint/function_lengths.py: the repository keeps every function outside tests within 80
lines, and the lint finds a long function (and only a long one) in a tree it is given."""
import os
import subprocess
import sys

SOURCE_DIR = os.environ["SUPPORTBENCH_SOURCE_DIR"]
LINT = os.path.join(SOURCE_DIR, "tools", "lint", "function_lengths.py")


def run(*args):
    return subprocess.run([sys.executable, LINT, *args], capture_output=True, text=True)


def function(name, body_lines):
    body = "".join(f"  x += {i};\n" for i in range(body_lines))
    return f"int {name}(int x) {{\n{body}  return x;\n}}\n"


def test_the_repository_has_no_function_over_80_lines():
    r = run(SOURCE_DIR)
    assert r.returncode == 0, r.stdout + r.stderr


def test_a_function_over_the_limit_is_listed_and_one_at_it_is_not(tmp_path):
    (tmp_path / "core").mkdir()
    # 1 signature line + 78 body lines + return + closing brace = 81 lines; 77 give 80.
    (tmp_path / "core" / "a.cc").write_text(
        function("Long", 78) + "\n" + function("AtTheLimit", 77) +
        '\nconst char* s = "}}}";  // {{{ braces in a string and a comment\n')
    (tmp_path / "tests").mkdir()
    (tmp_path / "tests" / "t.cc").write_text(function("LongTest", 200))
    r = run(str(tmp_path))
    assert r.returncode == 1
    assert r.stdout.splitlines() == ["core/a.cc:1: 81 lines: int Long(int x) {"], r.stdout
    assert "1 function(s) over 80 lines" in r.stderr


def test_bad_arguments_exit_2_naming_the_value(tmp_path):
    r = run("--max", "0", str(tmp_path))
    assert r.returncode == 2 and "--max must be at least 1, got 0" in r.stderr
    r = run(str(tmp_path / "missing"))
    assert r.returncode == 2 and "missing" in r.stderr
