#!/usr/bin/env python3
"""Writes legacy/tvs14.deck from the transcription of the report's Tables 1-7
(/work/shared/reference/tvs14.json, or the path given): the 14-coordinate TVS car, punched
as Table 8 is: control cards, 7/8/9, title, the two components, segment 2 keeping the six
lowest truck modes, segment 3 with Table 7's G and IARANG, NTYPE=4, 6/7/8/9.
Only non-zero values are punched (a column from its first to its last non-zero row),
column 1 blank, at most 80 columns, lists broken after a comma."""
import json
import sys

src = sys.argv[1] if len(sys.argv) > 1 else "/work/shared/reference/tvs14.json"
out = sys.argv[2] if len(sys.argv) > 2 else "tvs14.deck"
t = json.load(open(src))


def num(v):
    """A FORTRAN constant the way the report punches them: 60., 1.33E4, -5E5, 41.5."""
    if v == int(v) and abs(v) < 1e4:
        return "%d." % int(v)
    if abs(v) >= 1e4:
        m, e = ("%.6e" % v).split("e")
        m = m.rstrip("0").rstrip(".")
        return "%sE%d" % (m, int(e))
    return repr(float(v))


def ints(vs):
    return ["%d" % v for v in vs]


class Cards:
    def __init__(self):
        self.cards = []
        self.line = ""

    def flush(self):
        if self.line:
            self.cards.append(" " + self.line)
            self.line = ""

    def card(self, text):
        self.flush()
        self.cards.append(" " + text)

    def item(self, name, values):
        """NAME=v1,v2,... broken after a comma, never beyond column 80."""
        tokens = [name + "=" + values[0] + ","] + [v + "," for v in values[1:]]
        for tok in tokens:
            if len(self.line) + len(tok) > 79:
                self.flush()
            self.line += tok

    def matrix(self, name, rows, fmt=num):
        n, m = len(rows), len(rows[0])
        for j in range(m):
            nz = [i for i in range(n) if rows[i][j] != 0]
            if not nz:
                continue
            first, last = nz[0], nz[-1]
            self.item("%s(%d,%d)" % (name, first + 1, j + 1),
                      [fmt(rows[i][j]) if rows[i][j] != 0 else "0" for i in range(first, last + 1)])
        self.flush()


def phi_fmt(v):
    return "%d" % v if v == int(v) else num(v)


d = Cards()
control = ["$SEQUENCE,CAS.", "$CHARGE,57901R3-001.", "JOB,CM250000,T300,P6.",
           "ATTACH(LGO,CASB)", "SET(0)", "LOAD(LGO)", "NOGO.", "TEMP.", "7/8/9"]
d.card("14 DEGREE OF FREEDOM TVS CAR, TABLES 1-7 *** TWO TRUCKS AND A BODY")

truck, body, t7 = t["truck_component"], t["body_component"], t["table7"]
d.card("$START NTYPE=1,NEWTAP=0,")
d.card("$END")
d.card("$COMPO")
d.card("COMNAM=1.00,NJ=%d," % truck["nj"])
d.card("IFOUT=0,")
d.card("NCON=%d,NRIGS=%d," % (truck["ncon"], truck["nrigs"]))
d.card("ISYMC=1,ISYMK=1,")
d.matrix("AMASS", truck["table2_mass"])
d.matrix("DAMP", truck["table3_damping"])
d.matrix("STIFF", truck["table4_stiffness"])
d.item("NFREE=%d,NCORCN(1)" % truck["nfree"], ints(truck["free_coordinates"]))
d.flush()
d.matrix("PHI", truck["table5_phi"], phi_fmt)
d.card("$END")

d.card("$START NTYPE=1,NEWTAP=1,")
d.card("$END")
d.card("$COMPO")
d.card("COMNAM=2.00,NJ=%d," % body["nj"])
d.card("IFOUT=0,")
d.card("NCON=%d,NRIGS=%d," % (body["ncon"], body["nrigs"]))
d.card("NFREE=%d," % body["nfree"])
d.matrix("AMASS", body["table6_mass"])
d.matrix("PHI", body["phi"], phi_fmt)
d.card("$END")

s2 = t["segment2_for_table9"]
d.card("$START NTYPE=2,")
d.card("$END")
d.card("$EDITT")
d.item("NMODE2(1)", ints(s2["nmode2"]))
d.flush()
d.item("MODES(1,1)", ints(s2["modes_component_1"]))
d.flush()
d.card("$END")

d.card("$START NTYPE=3,")
d.card("$END")
d.card("$SYN")
d.card("IFOUT=0,NCOMP=%d,NROWG=%d," % (len(t7["prenam"]), t7["nrowg"]))
d.item("PRENAM(1)", ["%.2f" % p for p in t7["prenam"]])
d.flush()
d.matrix("G", t7["G"], phi_fmt)
d.item("IARANG(1)", ints(t7["iarang"]))
d.flush()
d.card("$END")
d.card("$START NTYPE=4,$END")

lines = control + d.cards + ["6/7/8/9"]
assert all(len(l) <= 80 for l in lines)
open(out, "w").write("\n".join(lines) + "\n")
