"""`cmake --install BUILD --prefix P`: the layout under P, and the installed program running the
installed decks from another directory with nothing from the checkout."""

import os
import subprocess
import unittest

from support import BINARY, BUILD, SANITIZED, SOURCE, listing, run, scratch, tool


class InstalledProgram(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = scratch("install")
        cls.prefix = cls.tmp.path / "prefix"
        tool(["cmake", "--install", BUILD, "--prefix", cls.prefix])
        cls.program = cls.prefix / "bin" / "dynalist"
        cls.share = cls.prefix / "share"
        cls.elsewhere = cls.tmp.path / "elsewhere"  # neither the checkout nor the prefix
        cls.elsewhere.mkdir()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_layout(self):
        self.assertTrue(os.access(self.program, os.X_OK), self.program)
        expected = [
            "man/man1/dynalist.1",
            "bash-completion/completions/dynalist",
            "doc/dynalist/README.md",
            *(f"doc/dynalist/docs/{p.name}" for p in (SOURCE / "docs").glob("*.md")),
            *(f"dynalist/legacy/{p.name}" for p in (SOURCE / "legacy").glob("*.deck")),
            "dynalist/legacy/tvs14-vehicle.json",
            "dynalist/legacy/README.md",
            *(f"dynalist/schema/{p.name}" for p in (SOURCE / "docs/schema").glob("*.json")),
        ]
        missing = [e for e in expected if not (self.share / e).is_file()]
        self.assertEqual(missing, [])
        self.assertGreaterEqual(len(list((self.share / "dynalist/legacy").glob("*.deck"))), 4)
        self.assertEqual(len(list((self.share / "dynalist/schema").glob("*.schema.json"))), 5)
        self.assertFalse((self.share / "doc/dynalist/docs/man").exists(),
                         "the man page's template is a source, not documentation")

    def test_installed_man_page_and_completion_are_the_builds(self):
        for built, installed in [(BUILD / "dynalist.1", "man/man1/dynalist.1"),
                                 (BUILD / "dynalist.bash-completion",
                                  "bash-completion/completions/dynalist")]:
            self.assertEqual((self.share / installed).read_bytes(), built.read_bytes(), installed)

    def test_runs_an_installed_deck_from_another_directory(self):
        deck = self.share / "dynalist/legacy/tvs14.deck"
        env = {"PATH": f"{self.prefix / 'bin'}:/usr/bin:/bin", "HOME": str(self.elsewhere)}
        got = run(["run", "--reproducible", deck, "--tape-dir", "tapes"], binary="dynalist",
                  cwd=self.elsewhere, env=env)
        self.assertEqual(got.returncode, 0, got.stderr)
        self.assertIn("EIGENVALUES", got.stdout)
        self.assertTrue((self.elsewhere / "tapes").is_dir(), "the tapes go where --tape-dir says")
        built = listing(BINARY, deck, self.tmp.path / "built-tapes", self.elsewhere)
        self.assertEqual(got.stdout, built.stdout, "the installed program prints the build's listing")

    def test_hunts_the_installed_vehicle_from_another_directory(self):
        vehicle = self.share / "dynalist/legacy/tvs14-vehicle.json"
        got = run(["hunt", vehicle, "--speeds", "650:750:50", "--json", "hunt.json", "--plot",
                   "hunt.svg"], binary=self.program, cwd=self.elsewhere)
        self.assertEqual(got.returncode, 0, got.stderr)
        self.assertIn("critical speed", got.stdout)
        for written in ["hunt.json", "hunt.svg.gp", "hunt.svg.dat"]:
            self.assertTrue((self.elsewhere / written).is_file(), written)

    def test_runs_with_the_checkout_hidden(self):
        # A mount namespace with an empty tmpfs over the source and the build trees: any file
        # the program wanted from the checkout is not there.
        trees = {str(SOURCE.resolve()), str(BUILD.resolve())}
        trees = sorted(t for t in trees if not any(t.startswith(o + "/") for o in trees))
        if any(str(self.prefix.resolve()).startswith(t + "/") for t in trees):
            self.skipTest("the scratch directory is inside the checkout")
        probe = subprocess.run(["unshare", "-r", "-m", "true"], capture_output=True, check=False)
        if probe.returncode != 0:
            self.skipTest("unshare -r -m is not allowed here: " + probe.stderr.decode().strip())
        hide = " && ".join(f"mount -t tmpfs none '{t}'" for t in trees)
        script = (f"{hide} && test -z \"$(ls -A '{SOURCE.resolve()}')\" && exec '{self.program}' "
                  f"run --reproducible '{self.share}/dynalist/legacy/tvs14.deck' "
                  f"--tape-dir hidden-tapes")
        got = subprocess.run(["unshare", "-r", "-m", "sh", "-c", script], cwd=self.elsewhere,
                             capture_output=True, text=True, check=False)
        self.assertEqual(got.returncode, 0, got.stderr)
        built = listing(BINARY, self.share / "dynalist/legacy/tvs14.deck",
                        self.tmp.path / "built-tapes-2", self.elsewhere)
        self.assertEqual(got.stdout, built.stdout)

    @unittest.skipIf(SANITIZED, "the sanitizers keep source file names for their reports")
    def test_the_program_names_no_path_of_the_checkout(self):
        # Its constant strings are where a path into the source or build tree would be.
        rodata = self.tmp.path / "rodata"
        tool(["objcopy", "-O", "binary", "--only-section=.rodata", self.program, rodata])
        data = rodata.read_bytes()
        self.assertGreater(len(data), 1000)
        for tree in {str(SOURCE.resolve()), str(BUILD.resolve())}:
            self.assertNotIn(tree.encode(), data, f"{self.program} names {tree}")


if __name__ == "__main__":
    unittest.main()
