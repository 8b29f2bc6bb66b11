#!/usr/bin/env python3
"""lablight's bash completion and man page against the program: option names complete to
every option of --help, each fixed-value option to the values the program's own message
lists ("expected a, b or c"), files by extension; the man page lists every option of --help.
Usage: test_completion.py LABLIGHT COMPLETION MAN_PAGE"""
import os
import re
import subprocess
import sys
import tempfile
import unittest

LABLIGHT, COMPLETION, MAN_PAGE = map(os.path.abspath, sys.argv[1:4])


def complete(*words, cwd=None):
    """What Tab offers after `lablight WORDS...` (the last word is the one being completed)."""
    line = " ".join(("lablight",) + words)
    script = f"""
source /usr/share/bash-completion/bash_completion
source {COMPLETION!r} || exit 1
COMP_WORDS=(lablight {" ".join(repr(w) for w in words)})
COMP_CWORD={len(words)}
COMP_LINE={line!r}
COMP_POINT={len(line)}
_lablight {LABLIGHT!r} {words[-1]!r} {(("lablight",) + words)[-2]!r}
printf '%s\\n' "${{COMPREPLY[@]}}"
"""
    out = subprocess.run(["bash", "-c", script], cwd=cwd, capture_output=True, text=True, check=True).stdout
    return sorted(filter(None, out.split("\n")))


def help_options():
    text = subprocess.run([LABLIGHT, "--help"], capture_output=True, text=True, check=True).stdout
    return sorted(set(re.findall(r"^\s+(?:-\w,)?(--[\w-]+)", text, re.M)))


def expected_values(option):
    """The values the program names when given a bad one."""
    run = subprocess.run([LABLIGHT, option, "bogus", "--output", "/dev/null/x.png"], capture_output=True, text=True)
    found = re.search(r"expected ([^)']+?)(?:\)|, got|$)", run.stderr)
    assert found, run.stderr
    return sorted(re.split(r", | or ", found.group(1).strip()))


class Completion(unittest.TestCase):
    def test_options_are_those_of_help(self):
        options = help_options()
        self.assertGreater(len(options), 40)
        self.assertEqual(complete("--"), options)
        self.assertEqual(complete("--sha"), ["--shading", "--shadow-kernel", "--shadow-resolution", "--shadows"])

    def test_fixed_values_are_the_programs(self):
        for option in ("--backend", "--shading", "--color-space", "--anti-aliasing", "--shadow-kernel",
                       "--colormap", "--representation", "--reference-metric", "--up"):
            with self.subTest(option=option):
                self.assertEqual(complete(option, ""), expected_values(option))
        self.assertEqual(complete("--colormap", "in"), ["inferno"])

    def test_files_by_extension(self):
        with tempfile.TemporaryDirectory() as folder:
            for name in ("crate.obj", "lab8.json", "field.vtu", "notes.txt", "shot.png"):
                open(os.path.join(folder, name), "w").close()
            os.mkdir(os.path.join(folder, "models"))
            self.assertEqual(complete("", cwd=folder), ["crate.obj", "field.vtu", "lab8.json", "models"])
            self.assertEqual(complete("--output", "", cwd=folder), ["models", "shot.png"])
            self.assertEqual(complete("--report", "", cwd=folder), ["models"])

    def test_a_value_of_the_users_own_completes_nothing(self):
        with tempfile.TemporaryDirectory() as folder:
            open(os.path.join(folder, "crate.obj"), "w").close()
            self.assertEqual(complete("--resolution", "", cwd=folder), [])
            self.assertEqual(complete("-j", "", cwd=folder), [])
            self.assertEqual(complete("--resolution", "640,480", "", cwd=folder), ["crate.obj"])


class ManPage(unittest.TestCase):
    def test_every_option_of_help(self):
        page = subprocess.run(["man", "-l", "-P", "cat", MAN_PAGE], capture_output=True, text=True,
                              env=dict(os.environ, MANWIDTH="200"), check=True).stdout
        listed = sorted(set(re.findall(r"^\s+(?:-\w,)?(--[\w-]+)", page, re.M)))
        self.assertEqual(listed, help_options())
        for section in ("SCENE FILES", "EXIT STATUS", "EXAMPLES"):
            self.assertIn(f"\n{section}\n", page)

    def test_groff_has_no_warnings(self):  # lintian's check of man pages
        run = subprocess.run(["man", "--warnings", "-E", "UTF-8", "-l", "-Tutf8", "-Z", MAN_PAGE], capture_output=True,
                             text=True, env=dict(os.environ, LC_ALL="C.UTF-8", MANROFFSEQ="", MANWIDTH="80"))
        self.assertEqual((run.returncode, run.stderr), (0, ""))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
