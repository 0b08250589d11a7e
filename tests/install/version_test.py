"""One version, project(VERSION) of CMakeLists.txt: --version, the listing's banner, the man
page and the package's configuration say the same (the .deb itself: deb_test.py)."""

import re
import unittest

from support import BINARY, BUILD, MAN_PAGE, SOURCE, VERSION, listing, run, scratch


class OneVersion(unittest.TestCase):
    def test_is_the_projects(self):
        project = re.search(r"^project\(dynalist VERSION (\S+)",
                            (SOURCE / "CMakeLists.txt").read_text(), re.M)
        self.assertIsNotNone(project)
        self.assertEqual(project.group(1), VERSION)

    def test_version_flag(self):
        got = run(["--version"])
        self.assertEqual((got.returncode, got.stdout), (0, f"dynalist {VERSION}\n"))

    def test_listing_banner(self):
        with scratch("version") as tmp:
            got = listing(BINARY, SOURCE / "legacy/table8-two-axle.deck", f"{tmp}/tapes", tmp)
        self.assertEqual(got.returncode, 0, got.stderr)
        self.assertRegex(got.stdout, rf"\n \*  VERSION  DYNALIST {re.escape(VERSION)}\n")

    def test_man_page(self):
        th = re.search(r"^\.TH (.*)$", MAN_PAGE.read_text(), re.M)
        self.assertIsNotNone(th)
        self.assertIn(f'"dynalist {VERSION}"', th.group(1))

    def test_package(self):
        config = (BUILD / "CPackConfig.cmake").read_text()
        self.assertIn(f'set(CPACK_PACKAGE_VERSION "{VERSION}")', config)


if __name__ == "__main__":
    unittest.main()
