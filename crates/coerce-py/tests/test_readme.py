"""The README's PyTorch snippet runs as written (on the coarse shirt made by the CLI) and its
loss falls."""

import pathlib
import re
import subprocess


def test_the_readme_snippet_trains_through_both_layers(tmp_path, coerce_bin, monkeypatch):
    readme = (pathlib.Path(__file__).resolve().parents[3] / "README.md").read_text()
    block = re.search(r"<!-- readme-snippet: torch.*?-->\n```python\n(.*?)```", readme, re.S).group(1)
    subprocess.run([coerce_bin, "garment", "--preset", "coarse", "--out", str(tmp_path / "shirt.obj")],
                   check=True, capture_output=True)
    monkeypatch.chdir(tmp_path)
    # the snippet, with its losses recorded
    code = block.replace("opt.zero_grad();", "losses.append(loss.item()); opt.zero_grad();")
    scope = {"losses": []}
    exec(compile(code, "README.md", "exec"), scope)
    losses = scope["losses"]
    print("README snippet losses:", ["%.3e" % l for l in losses])
    assert len(losses) == 5 and losses[-1] < losses[0]
    assert scope["log_mu"].grad is not None
