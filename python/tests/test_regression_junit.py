"""`ftsim regression --records ... --junit FILE` writes JUnit XML that real parsers read: Python's
xml.etree and junitparser (PyPI), the library CI tools' plugins build on. One testcase per record
and quantity, value and tolerance in the message, failures exactly the cases out of tolerance.

Data: ../shared/data/esso_osaka (FRT-DS-ESSO; Wakita et al. 2022, doi 10.1007/s00773-021-00867-1;
Miyauchi et al. 2022, doi 10.1007/s00773-022-00889-3; CC BY-NC-SA 4.0)."""
import json
import re
import xml.etree.ElementTree as ET

import junitparser

from conftest import ROOT

QUANTITIES = {"rmse_u_m_s", "rmse_v_m_s", "rmse_r_deg_s", "rmse_heading_deg",
              "max_position_error_m", "end_position_error_m"}
SHIP = "config/ships/esso_osaka_model"


def regression(cli, records, ship, junit):
    p = cli("regression", "--records", records, "--ship", ship, "--junit", junit, "--json",
            check=False)
    return p.returncode, json.loads(p.stdout)


def test_esso_berthing_junit_is_valid_and_complete(cli, tmp_path):
    junit = tmp_path / "berthing.xml"
    rc, j = regression(cli, "config/records/esso_osaka/berthing", SHIP, junit)
    assert rc == 0
    root = ET.parse(junit).getroot()
    assert root.tag == "testsuites"
    cases = root.findall("./testsuite/testcase")
    assert len(cases) == 8 * 6 == len(j["cases"]) == int(root.get("tests"))
    assert {c.get("name") for c in cases} == QUANTITIES
    # junitparser: every case passed, the message carries value and tolerance as in the JSON.
    xml = junitparser.JUnitXml.fromfile(str(junit))
    seen = 0
    by_key = {(c["suite"], c["case"]): c for c in j["cases"]}
    for suite in xml:
        for case in suite:
            assert case.is_passed
            m = re.fullmatch(r"(\w+) = (\S+), tolerance (\S+)", case.system_out.strip())
            assert m, case.system_out
            ref = by_key[(suite.name, case.name)]
            assert abs(float(m.group(2)) - ref["value"]) <= 1e-5 * max(1.0, ref["value"])
            assert float(m.group(3)) == ref["tolerance"]
            assert float(m.group(2)) <= float(m.group(3))
            seen += 1
    assert seen == 48


def test_failing_cases_are_junit_failures_and_exit_4(cli, tmp_path):
    # The berthing records with guards tighter than the model's errors on two quantities.
    data = ROOT.parent / "shared" / "data" / "esso_osaka" / "berthing"
    mapping = ROOT / "config" / "records" / "esso_osaka" / "replay_mapping.txt"
    (tmp_path / "records.lst").write_text(
        f"mapping {mapping}\n{data}/berthing_12-Nov-2020_11_*.csv rmse_r_deg_s=0.001 "
        "rmse_u_m_s=10\n")
    junit = tmp_path / "fail.xml"
    rc, j = regression(cli, tmp_path, SHIP, junit)
    assert rc == 4
    xml = junitparser.JUnitXml.fromfile(str(junit))
    failures, passes = [], []
    for suite in xml:
        for case in suite:
            (passes if case.is_passed else failures).append(case)
    assert len(failures) == j["failed"] == 5  # the five 11:* records, rmse_r each
    assert len(passes) == 5
    for case in failures:
        assert case.name == "rmse_r_deg_s"
        (res,) = case.result
        assert isinstance(res, junitparser.Failure)
        assert "tolerance 0.001" in res.message


def test_lng_summary_cases_junit(cli, tmp_path):
    junit = tmp_path / "lng.xml"
    rc, j = regression(cli, "config/calibration", "config/ships/qflex_lng", junit)
    assert rc == 4  # the known misses of tests/regression/test_qflex_recorded.cpp
    xml = junitparser.JUnitXml.fromfile(str(junit))
    n = sum(1 for s in xml for _ in s)
    f = sum(1 for s in xml for c in s if not c.is_passed)
    assert n == len(j["cases"]) and f == j["failed"] > 0
    assert int(ET.parse(junit).getroot().get("failures")) == f
