"""`cpack -G DEB` in the build directory: dynalist_VERSION_ARCH.deb, its control fields (Depends
from dpkg-shlibdeps), its contents, and the program unpacked from it (dpkg-deb -x) running a
packaged deck."""

import re
import shutil
import subprocess
import unittest

from support import BINARY, BUILD, VERSION, listing, scratch, tool


def alternatives(field):
    """'a (>= 1), b | c' -> [['a', ...], ['b', 'c']]: the package names of each group."""
    return [[re.sub(r"\s*\(.*\)", "", alt).strip() for alt in group.split("|")]
            for group in field.split(",") if group.strip()]


class DebianPackage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = scratch("deb")
        cls.arch = tool(["dpkg", "--print-architecture"]).strip()
        tool(["cpack", "-G", "DEB", "--config", BUILD / "CPackConfig.cmake", "-B", cls.tmp.path],
             cwd=BUILD)
        cls.deb = cls.tmp.path / f"dynalist_{VERSION}_{cls.arch}.deb"

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def field(self, name):
        return tool(["dpkg-deb", "--field", self.deb, name]).strip()

    def test_file_name_is_debians(self):
        self.assertTrue(self.deb.is_file(), [p.name for p in self.tmp.path.iterdir()])

    def test_control_fields(self):
        self.assertEqual(self.field("Package"), "dynalist")
        self.assertEqual(self.field("Version"), VERSION)
        self.assertEqual(self.field("Architecture"), self.arch)
        depends = alternatives(self.field("Depends"))
        names = {n for group in depends for n in group}
        for library in ["libc6", "libstdc++6"]:
            self.assertIn(library, names, depends)
        # LAPACK and BLAS by their sonames' alternatives, so that any implementation will do
        self.assertTrue(any("liblapack.so.3" in g for g in depends), depends)
        self.assertTrue(any("libblas.so.3" in g for g in depends), depends)
        self.assertFalse(any("libopenblas" in n for n in names),
                         f"OpenBLAS is a choice of update-alternatives, not a dependency: {depends}")
        recommends = {n for g in alternatives(self.field("Recommends")) for n in g}
        self.assertIn("gnuplot-nox", recommends)

    def test_contents(self):
        listed = tool(["dpkg-deb", "--contents", self.deb])
        for path in ["./usr/bin/dynalist", "./usr/share/man/man1/dynalist.1",
                     "./usr/share/bash-completion/completions/dynalist",
                     "./usr/share/doc/dynalist/README.md",
                     "./usr/share/dynalist/legacy/tvs14.deck",
                     "./usr/share/dynalist/legacy/tvs14-vehicle.json",
                     "./usr/share/dynalist/schema/model.schema.json"]:
            self.assertRegex(listed, rf"\s{re.escape(path)}\n", path)

    def test_unpacked_program_runs_a_packaged_deck(self):
        root = self.tmp.path / "root"
        tool(["dpkg-deb", "-x", self.deb, root])
        elsewhere = self.tmp.path / "elsewhere"
        elsewhere.mkdir()
        deck = root / "usr/share/dynalist/legacy/tvs14.deck"
        got = listing(root / "usr/bin/dynalist", deck, "tapes", elsewhere)
        self.assertEqual(got.returncode, 0, got.stderr)
        self.assertEqual(got.stdout, listing(BINARY, deck, "built-tapes", elsewhere).stdout)

    @unittest.skipUnless(shutil.which("apt-get"), "no apt-get")
    def test_apt_can_install_it(self):
        # apt resolves the Depends against the machine's package lists: a simulation, nothing
        # is installed. Without lists (apt-get update never ran) there is nothing to ask.
        done = subprocess.run(["apt-get", "install", "--simulate", "--quiet", self.deb],
                              capture_output=True, text=True, check=False)
        if done.returncode != 0 and "Unable to locate package libc6" in subprocess.run(
                ["apt-get", "install", "--simulate", "--quiet", "libc6"], capture_output=True,
                text=True, check=False).stderr:
            self.skipTest("apt has no package lists")
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)

if __name__ == "__main__":
    unittest.main()
