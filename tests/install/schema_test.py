"""The JSON Schemas of docs/schema/ with a real validator (Debian's python3-jsonschema): each
is a valid draft 2020-12 schema; every JSON file the suite has the program write (models,
results, hunt results, tape dumps) and the vehicle file validate; and wrong files are
rejected by the schema and by the program, which answers with its own error naming the
JSON pointer (the schema documents and checks; it is not the reader)."""

import copy
import json
import unittest

import jsonschema

from support import SOURCE, run, scratch

SCHEMA_DIR = SOURCE / "docs/schema"
SCHEMAS = ["model", "results", "hunt", "vehicle", "tape-dump"]
VEHICLE = SOURCE / "legacy/tvs14-vehicle.json"


def validator(name):
    schema = json.loads((SCHEMA_DIR / f"{name}.schema.json").read_text())
    return jsonschema.Draft202012Validator(schema)


def problems(name, document):
    return [f"{'/'.join(map(str, e.absolute_path))}: {e.message}"
            for e in validator(name).iter_errors(document)]


def decks():
    """Every deck of the suite: legacy/ and tests/data/ (which the suite also converts back and
    runs as models), and the fault decks; with whether it is one of the first. The massless
    fault decks run whole too: theirs are the version-2 tapes (static vectors)."""
    for folder, whole in [("legacy", True), ("tests/data/json", True),
                          ("tests/faults/decks", False)]:
        for deck in sorted((SOURCE / folder).glob("*.deck")):
            yield deck, whole or deck.name.startswith("massless-")


class Schemas(unittest.TestCase):
    def test_are_draft_2020_12(self):
        self.assertEqual(sorted(p.name for p in SCHEMA_DIR.glob("*.json")),
                         sorted(f"{n}.schema.json" for n in SCHEMAS))
        for name in SCHEMAS:
            schema = json.loads((SCHEMA_DIR / f"{name}.schema.json").read_text())
            self.assertEqual(schema["$schema"], "https://json-schema.org/draft/2020-12/schema")
            jsonschema.Draft202012Validator.check_schema(schema)


class WhatTheProgramWrites(unittest.TestCase):
    """Runs the commands the suite runs, into a scratch directory, and validates each file."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = scratch("schema")
        cls.written = {name: [] for name in SCHEMAS}
        cls.failures = []
        for deck, whole in decks():
            cls.deck_outputs(deck, whole)
        cls.vehicle_outputs()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    @classmethod
    def dynalist(cls, *args):
        got = run(args, cwd=cls.tmp.path)
        return got.returncode

    @classmethod
    def expect(cls, kind, path):
        if path.is_file():
            cls.written[kind].append(path)
        else:
            cls.failures.append(f"{path.name} not written")

    @classmethod
    def deck_outputs(cls, deck, whole, stem=None):
        """The model of DECK and the results of running it; for a `whole` deck also the
        round trip deck -> model -> deck -> model, the results of the model and the tapes."""
        stem = stem or f"{deck.parent.name}-{deck.stem}"
        d = cls.tmp.path
        model = d / f"{stem}.json"
        if cls.dynalist("convert", deck, "-o", model) != 0:
            return  # a deck with reading errors: no model (tests/faults checks its errors)
        cls.expect("model", model)
        again = d / f"{stem}-again.deck"
        if whole and cls.dynalist("convert", model, "-o", again) == 0 and \
                cls.dynalist("convert", again, "-o", d / f"{stem}-again.json") == 0:
            cls.expect("model", d / f"{stem}-again.json")
        runs = [(deck, "deck")] + ([(model, "model")] if whole else [])
        for source, tag in runs:
            tapes = d / f"{stem}-{tag}.tapes"
            results = d / f"{stem}-{tag}.results.json"
            if cls.dynalist("run", source, "--tape-dir", tapes, "-o", d / "listing",
                            "--json", results) == 0:
                cls.expect("results", results)
            for tape in sorted(tapes.glob("*.tape")) if tapes.is_dir() else []:
                dump = d / f"{stem}-{tag}-{tape.stem}.dump.json"
                with open(dump, "w", encoding="utf-8") as out:
                    got = run(["tape", "dump", tape, "--json"])
                    out.write(got.stdout)
                if got.returncode == 0:
                    cls.expect("tape-dump", dump)

    @classmethod
    def vehicle_outputs(cls):
        d = cls.tmp.path
        cls.written["vehicle"].append(VEHICLE)
        for stem, args in [("hunt", ["--speeds", "600:800:25"]),
                           ("hunt-keep6-qz", ["--speeds", "650:750:10", "--keep", "6", "--solver",
                                              "qz"]),
                           ("hunt-stable", ["--speeds", "100:300:100"]),
                           ("hunt-below-range", ["--speeds", "mph:550:600:25"])]:
            if cls.dynalist("hunt", VEHICLE, *args, "--json", d / f"{stem}.json") == 0:
                cls.expect("hunt", d / f"{stem}.json")
            else:
                cls.failures.append(f"hunt {' '.join(args)} failed")
        if cls.dynalist("deck", VEHICLE, "--speed", "450", "-o", d / "tvs14-450.deck") == 0:
            cls.deck_outputs(d / "tvs14-450.deck", True, "vehicle-450")
        else:
            cls.failures.append("dynalist deck failed")

    def test_every_command_wrote_its_file(self):
        self.assertEqual(self.failures, [])
        counts = {k: len(v) for k, v in self.written.items()}
        for kind, at_least in [("model", 20), ("results", 10), ("tape-dump", 8), ("hunt", 4)]:
            self.assertGreaterEqual(counts[kind], at_least, counts)

    def test_every_file_validates(self):
        for kind, files in self.written.items():
            for path in files:
                with self.subTest(file=path.name):
                    self.assertEqual(problems(kind, json.loads(path.read_text())), [])

    def test_the_hunts_cover_both_critical_speed_forms(self):
        docs = [json.loads(p.read_text()) for p in self.written["hunt"]]
        self.assertTrue(any(d["critical_speed"] is None for d in docs))
        self.assertTrue(any(d["critical_speed"] is not None for d in docs))
        self.assertTrue(any(d["critical_speed"] and d["critical_speed"]["below_range"]
                            for d in docs))


def mutated(document, change):
    doc = copy.deepcopy(document)
    change(doc)
    return doc


class Rejections(unittest.TestCase):
    """Wrong files: the schema rejects them; for the files the program reads, so does the
    program, with its own message naming the JSON pointer."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = scratch("schema-rejects")
        d = cls.tmp.path
        run(["convert", SOURCE / "legacy/table8-two-axle.deck", "-o", d / "model.json"])
        run(["run", d / "model.json", "--tape-dir", d / "t", "-o", d / "listing", "--json",
             d / "results.json"])
        run(["hunt", VEHICLE, "--speeds", "650:750:50", "--json", d / "hunt.json"])
        cls.docs = {name: json.loads((d / f"{name}.json").read_text())
                    for name in ["model", "results", "hunt"]}
        cls.docs["vehicle"] = json.loads(VEHICLE.read_text())
        tapes = sorted((d / "t").glob("*.tape"))
        cls.docs["tape-dump"] = json.loads(run(["tape", "dump", tapes[0], "--json"]).stdout)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_unchanged_files_validate(self):
        for name, doc in self.docs.items():
            self.assertEqual(problems(name, doc), [], name)

    def rejected_by_both(self, name, change, pointer, command):
        doc = mutated(self.docs[name], change)
        self.assertNotEqual(problems(name, doc), [], f"the {name} schema accepts it")
        bad = self.tmp.path / f"bad-{name}.json"
        bad.write_text(json.dumps(doc))
        got = run([a if a != "FILE" else bad for a in command], cwd=self.tmp.path)
        self.assertEqual(got.returncode, 2, got.stderr)
        self.assertIn(f"{bad}:{pointer}: error:", got.stderr)

    def test_wrong_models(self):
        step = "/steps/0/component"
        cases = [
            (lambda d: d["steps"][0]["component"].update(stifness=[[0.0]]), f"{step}/stifness"),
            (lambda d: d["steps"][0]["component"].update(nj=0), f"{step}/nj"),
            (lambda d: d["steps"][0]["component"].pop("mass"), f"{step}/mass"),
            (lambda d: d["steps"][0]["component"].update(isymk=2), f"{step}/isymk"),
            (lambda d: d["steps"][0].update(ntype=5), "/steps/0/ntype"),
            (lambda d: d["steps"][2].update(modes=[[0], []]), "/steps/2/modes/0/0"),
            (lambda d: d["steps"][3].update(iarang=[1] * 10), "/steps/3/iarang/1"),
            (lambda d: d.update(version=2), "/version"),
            (lambda d: d.update(title="TAB\tIN THE TITLE"), "/title"),
            (lambda d: d.update(format="dynalist-vehicle"), "/format"),
            (lambda d: d["job"]["control_cards"].append("X" * 81), "/job/control_cards/8"),
        ]
        for change, pointer in cases:
            with self.subTest(pointer=pointer):
                self.rejected_by_both("model", change, pointer,
                                      ["run", "FILE", "--tape-dir", "t-bad", "-o", "listing"])

    def test_wrong_vehicles(self):
        p = "/parameters"
        cases = [
            (lambda d: d["parameters"].pop("truck_mass"), f"{p}/truck_mass"),
            (lambda d: d["parameters"]["truck_mass"].update(unit="kg"), f"{p}/truck_mass/unit"),
            (lambda d: d["parameters"]["body_mass"].update(value=0), f"{p}/body_mass/value"),
            (lambda d: d["parameters"]["cone_angle"].update(value=-0.1), f"{p}/cone_angle/value"),
            (lambda d: d["parameters"]["wheel_radius"].update(value="1.33"),
             f"{p}/wheel_radius/value"),
            (lambda d: d["parameters"].update(truck_mas={"value": 1, "unit": "slug"}),
             f"{p}/truck_mas"),
            (lambda d: d.update(version=2), "/version"),
            (lambda d: d.update(name=7), "/name"),
        ]
        for change, pointer in cases:
            with self.subTest(pointer=pointer):
                self.rejected_by_both("vehicle", change, pointer,
                                      ["deck", "FILE", "--speed", "450", "-o", "bad.deck"])

    def test_wrong_outputs(self):
        cases = [
            ("results", lambda d: d["syntheses"][0].pop("roots")),
            ("results", lambda d: d["syntheses"][0]["roots"][0].update(real="-52.6")),
            ("results", lambda d: d["syntheses"][0]["roots"][0].update(frequency_hz=-1.0)),
            ("results", lambda d: d["syntheses"][0]["roots"][0]["eigenvector"][0].append(0.0)),
            ("results", lambda d: d.update(unknown=1)),
            ("results", lambda d: d.update(format="dynalist-model")),
            ("hunt", lambda d: d.pop("points")),
            ("hunt", lambda d: d["crossings"][0].update(direction="sideways")),
            ("hunt", lambda d: d.update(critical_speed=dict(d["crossings"][0]))),
            ("hunt", lambda d: d["critical_speed"].update(below_range="no")),
            ("hunt", lambda d: d["points"][0]["modes"][0].update(damping_ratio="0.2")),
            ("hunt", lambda d: d["units"].update(speed="mph")),
            ("hunt", lambda d: d.update(version=1)),
            ("tape-dump", lambda d: d.update(kind="scratch")),
            ("tape-dump", lambda d: d["components"][0].pop("eigenvectors")),
            ("tape-dump", lambda d: d["components"][0]["eigenvalues"][0].append(1.0)),
        ]
        for name, change in cases:
            with self.subTest(schema=name):
                self.assertNotEqual(problems(name, mutated(self.docs[name], change)), [])


if __name__ == "__main__":
    unittest.main()
