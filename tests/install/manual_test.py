"""The man page and the bash completion against the program's own --help: regenerated they are
the build's files, every command, option and description of every --help screen is in the
man page (read here with a walk of its own, not tools/cli-reference's), the page renders
without a groff warning, and the completion offers what --help lists."""

import re
import shutil
import subprocess
import sys
import unittest

from support import BINARY, COMPLETION, MAN_PAGE, SOURCE, VERSION, run


def help_screen(path):
    got = run([*path, "--help"])
    assert got.returncode == 0, got.stderr
    return got.stdout


def section(text, title):
    """The entry lines of a help section up to the blank line after it: "Positionals:",
    "Subcommands:", or for "Options" the options of "Options:" and of every option group."""
    body = re.split(r"^Usage: .*\n", text, maxsplit=1, flags=re.M)[-1]
    lines = []
    for m in re.finditer(r"^(\S.*):\n((?:.+\n)*)", body, re.M):
        if m.group(1) == title or (title == "Options" and
                                   m.group(1) not in ("Positionals", "Subcommands")):
            lines += m.group(2).splitlines()
    return lines


def entries(text, title):
    """(left column, description) of each entry of a section; a description may be on the
    next line, indented."""
    out = []
    for line in section(text, title):
        if line.startswith("  ") and not line.startswith("   "):
            left, _, desc = line[2:].partition("  ")
            out.append([left.strip(), desc.strip()])
        elif out:
            out[-1][1] = (out[-1][1] + " " + line.strip()).strip()
    return out


def commands(path=()):
    """Every command path the program's help lists, depth first."""
    for name, _ in entries(help_screen(list(path)), "Subcommands"):
        sub = (*path, name)
        yield sub
        yield from commands(sub)


def roff(text):
    return text.replace("\\", "\\e").replace("-", "\\-")


class ManPage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.page = MAN_PAGE.read_text(encoding="utf-8")
        cls.commands = list(commands())

    def man_section(self, path):
        title = roff(" ".join(["dynalist", *path]))
        m = re.search(rf'^\.SS "{re.escape(title)}"\n(.*?)(?=^\.S[SH] )', self.page, re.M | re.S)
        self.assertIsNotNone(m, f"no .SS for {title}")
        return m.group(1)

    def test_regenerated_it_is_the_builds(self):
        done = subprocess.run(
            [sys.executable, SOURCE / "tools/cli-reference", BINARY, "--template",
             SOURCE / "docs/man/dynalist.1.in", "--version", VERSION, "--man", MAN_PAGE,
             "--completion", COMPLETION, "--check"], capture_output=True, text=True, check=False)
        self.assertEqual(done.returncode, 0, done.stderr)

    def test_lists_the_commands_of_the_help(self):
        self.assertGreaterEqual(len(self.commands), 5)
        for path in self.commands:
            self.man_section(path)

    def test_every_option_and_description_of_every_help(self):
        for path in [(), *self.commands]:
            text = help_screen(list(path))
            body = self.man_section(path) if path else \
                self.page.split("\n.SH OPTIONS\n", 1)[1].split("\n.SH ", 1)[0]
            for title in ["Options", "Positionals"]:
                for left, desc in entries(text, title):
                    names = left.split(" ", 1)[0].split(",")
                    if names == ["-h", "--help"] and path:
                        continue  # said once, under OPTIONS
                    for name in names:
                        self.assertRegex(body, rf"\\f[BI]{re.escape(roff(name))}\\fR",
                                         f"{' '.join(path)} {name}")
                    self.assertIn(roff(desc), body, f"{' '.join(path)} {left}")
            for name, desc in entries(text, "Subcommands"):
                self.assertIn(roff(desc), self.page, f"{' '.join(path)} {name}")

    def test_hand_written_sections(self):
        titles = re.findall(r"^\.SH (.*)$", self.page, re.M)
        self.assertEqual(titles, ["NAME", "SYNOPSIS", "DESCRIPTION", "COMMANDS", "OPTIONS",
                                  "EXIT STATUS", "ENVIRONMENT", "FILES", "EXAMPLES", "SEE ALSO"])
        status = self.page.split("\n.SH EXIT STATUS\n", 1)[1].split("\n.SH ", 1)[0]
        self.assertEqual(re.findall(r"^\.B (\d)$", status, re.M), ["0", "1", "2", "3"])

    @unittest.skipUnless(shutil.which("groff"), "no groff (Debian package groff-base)")
    def test_renders_without_warnings(self):
        done = subprocess.run(["groff", "-man", "-Tutf8", "-ww", "-z", MAN_PAGE],
                              capture_output=True, text=True, check=False)
        self.assertEqual((done.returncode, done.stderr), (0, ""))


class Completion(unittest.TestCase):
    def complete(self, *words):
        """What bash offers for `dynalist WORDS...` (the last word being completed)."""
        words = ["dynalist", *words]
        script = (f"source '{COMPLETION}'\nCOMP_WORDS=({' '.join(repr(w) for w in words)})\n"
                  f"COMP_CWORD={len(words) - 1}\n_dynalist\nprintf '%s\\n' \"${{COMPREPLY[@]}}\"")
        done = subprocess.run(["bash", "--norc", "-c", script], capture_output=True, text=True,
                              check=False)
        self.assertEqual(done.returncode, 0, done.stderr)
        return sorted(w for w in done.stdout.splitlines() if w)

    def test_commands(self):
        top = [name for name, _ in entries(help_screen([]), "Subcommands")]
        self.assertEqual(self.complete(""), sorted(top))
        for path in commands():
            subs = [name for name, _ in entries(help_screen(list(path)), "Subcommands")]
            if subs:
                self.assertEqual(self.complete(*path, ""), sorted(subs), path)

    def test_options_and_their_choices(self):
        for path in commands():
            text = help_screen(list(path))
            options = entries(text, "Options")
            names = sorted(n for left, _ in options for n in left.split(" ", 1)[0].split(","))
            self.assertEqual(self.complete(*path, "-"), names, path)
            for left, _ in options:
                choices = re.search(r"\{([^}]*)\}", left)
                if choices:
                    want = sorted(c.split("->")[0] for c in choices.group(1).split(","))
                    option = left.split(" ", 1)[0].split(",")[-1]
                    self.assertEqual(self.complete(*path, option, ""), want, (path, option))

    def test_a_value_is_not_taken_for_a_command(self):
        # `dynalist run -o tape ...`: "tape" is the listing's file name, not the command
        self.assertIn("--json", self.complete("run", "-o", "tape", "--j"))


if __name__ == "__main__":
    unittest.main()
