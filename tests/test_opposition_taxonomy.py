"""Tables 3-5 (section III.3) against the reference file, and the taxonomy command."""

import json

import pytest

from cortexmodel.cli import main
from cortexmodel.errors import CortexmodelError
from cortexmodel.opposition.taxonomy import query, sources, taxonomy
from cortexmodel.paths import load_reference


def _ref_rows():
    ref = load_reference()["taxonomy_reanalysis"]
    return [(src, posture, [{"opposition": o["opposition"], "vf1": o["vf1"],
                             "vf2": [str(g) for g in o["vf2"]]} for o in opps])
            for src, rows in ref.items() for posture, opps in rows.items()]


def test_tables_equal_reference_row_by_row():
    mine = [(p.source, p.posture, [o.as_dict() for o in p.oppositions]) for p in taxonomy()]
    ref = _ref_rows()
    assert len(mine) == len(ref)
    for got, want in zip(mine, ref, strict=True):
        assert got == want


def test_query_filters():
    assert sources() == ("Schlesinger 1919", "Napier 1956", "Cutkosky and Wright 1986")
    side = [p.posture for p in query(opposition="side")]
    assert side == ["lateral pinch", "power grasp-b", "adducted thumb wrap", "lateral pinch"]
    assert [p.posture for p in query("cutkosky", vf2="3-5")] == ["light tool wrap"]
    with pytest.raises(CortexmodelError, match="allowed: pad, palm, side"):
        query(opposition="grip")
    with pytest.raises(CortexmodelError, match="allowed: Schlesinger 1919"):
        query("Landsmeer")


def test_taxonomy_cli_json(capsys):
    assert main(["taxonomy", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [(r["source"], r["posture"], r["oppositions"]) for r in rows] == _ref_rows()
    assert main(["taxonomy", "--source", "napier", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert {r["source"] for r in rows} == {"Napier 1956"} and len(rows) == 4


def test_taxonomy_cli_bad_source(capsys):
    assert main(["taxonomy", "--source", "nobody"]) == 2
    assert "unknown taxonomy source" in capsys.readouterr().err
