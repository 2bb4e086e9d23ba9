"""Bad inputs raise ftsim.InputError carrying the CLI's message (the text after
'ftsim: input error: ', with the file:line and field where there is one) in Python's terms (the
keyword for the CLI's option: python_terms), and the CLI exits 2."""
import math
import re
from pathlib import Path

import pytest

import ftsim
from ftsim._errors import python_terms

PREFIX = "ftsim: input error: "


def cli_message(cli, *args):
    p = cli(*args, check=False)
    assert p.returncode == 2, p.stderr
    line = p.stderr.strip().splitlines()[-1]
    assert line.startswith(PREFIX), line
    return python_terms(line[len(PREFIX):])


def test_missing_ship_folder(cli, tmp_path):
    msg = cli_message(cli, "zigzag", "--ship", "config/ships/nope", "--speed-kn", 8, "--rudder", 20,
                      "--heading", 5, "--out", tmp_path / "o")
    with pytest.raises(ftsim.InputError) as e:
        ftsim.zigzag("config/ships/nope", speed_kn=8, rudder=20, heading=5)
    assert str(e.value) == msg
    with pytest.raises(ftsim.InputError) as e:
        ftsim.Ship.load("config/ships/nope")
    assert "config/ships/nope" in str(e.value)


@pytest.mark.parametrize("args,kw", [
    (["--speed-kn", -3], dict(speed_kn=-3)),
    (["--speed-kn", 8, "--ukc", 1], dict(speed_kn=8, ukc=1)),  # shallower than the tables
    (["--speed-kn", 8, "--dt", 0], dict(speed_kn=8, dt=0)),
    (["--speed-kn", 8, "--rps", 99], dict(speed_kn=8, rps=99)),  # above max_rps
    (["--speed-kn", 8, "--first", "up"], dict(speed_kn=8, first="up")),
])
def test_bad_manoeuvre_values(cli, tmp_path, args, kw):
    msg = cli_message(cli, "zigzag", "--ship", "config/ships/qflex_lng", "--rudder", 20,
                      "--heading", 5, *args, "--out", tmp_path / "o")
    with pytest.raises(ftsim.InputError) as e:
        ftsim.zigzag("config/ships/qflex_lng", rudder=20, heading=5, **kw)
    assert str(e.value) == msg
    assert isinstance(e.value, ValueError)


def test_nan_is_not_a_number():
    with pytest.raises(ftsim.InputError, match=r"^rudder must be a finite number$"):
        ftsim.zigzag("config/ships/kvlcc2", speed_kn=8, rudder=math.nan, heading=5)


def test_misspelt_scenario_field_names_file_and_line(cli, tmp_path):
    bad = tmp_path / "bad.xml"
    config = str(Path("config").resolve())
    text = open("config/scenarios/default.xml").read()
    text = text.replace('name="heading"', 'name="headng"').replace('"../', f'"{config}/')
    bad.write_text(text)
    msg = cli_message(cli, "run", bad, "--out", tmp_path / "o")
    assert re.match(rf"{re.escape(str(bad))}:\d+: ", msg) and "headng" in msg  # file:line, field
    with pytest.raises(ftsim.InputError) as e:
        ftsim.run(bad)
    assert str(e.value) == msg


def test_missing_scenario_file(cli, tmp_path):
    msg = cli_message(cli, "run", "config/scenarios/nope.xml", "--out", tmp_path / "o")
    with pytest.raises(ftsim.InputError) as e:
        ftsim.run("config/scenarios/nope.xml")
    assert str(e.value) == msg


def test_bad_duration(cli, tmp_path):
    msg = cli_message(cli, "run", "config/scenarios/default.xml", "--duration", -1, "--out",
                      tmp_path / "o")
    with pytest.raises(ftsim.InputError) as e:
        ftsim.run("config/scenarios/default.xml", duration=-1)
    assert str(e.value) == msg


def test_accel_needs_a_rate(cli, tmp_path):
    msg = cli_message(cli, "accel", "--ship", "config/ships/kvlcc2", "--speed-kn", 5, "--out",
                      tmp_path / "o")
    with pytest.raises(ftsim.InputError) as e:
        ftsim.accel("config/ships/kvlcc2", speed_kn=5)
    assert str(e.value) == msg


def test_deep_nesting_is_an_input_error_not_a_crash(tmp_path):
    # 100,000 nested elements killed the interpreter (recursion in the XML reader; issue 24).
    (tmp_path / "ship.xml").write_text("<ship>" + "<a>" * 100000 + "</a>" * 100000 + "</ship>")
    with pytest.raises(ftsim.InputError, match="element depth limit"):
        ftsim.Ship.load(str(tmp_path))
