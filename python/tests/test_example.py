# python/examples/mesh_example_1.py runs and writes its picture
import os
import pathlib
import subprocess
import sys

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "mesh_example_1.py"


def test_mesh_example_1(tmp_path):
    png = tmp_path / "ex1.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    proc = subprocess.run([sys.executable, str(EXAMPLE), "-o", str(png), "--dpi", "60"], env=env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "Example I:" in proc.stdout and png.stat().st_size > 10000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
