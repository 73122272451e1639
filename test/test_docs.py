"""The docs site builds offline and strict: a broken link or a remote script fails the suite."""
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_the_docs_site_builds_strict_and_offline(tmp_path):
    run = subprocess.run(['bash', str(ROOT / 'scripts' / 'build_docs.sh'), str(tmp_path / 'site')],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, (run.stdout + run.stderr)[-3000:]
    assert (tmp_path / 'site' / 'index.html').is_file()
    assert (tmp_path / 'site' / 'results' / 'index.html').is_file()
