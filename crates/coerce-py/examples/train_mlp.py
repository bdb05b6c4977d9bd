"""Train a small PyTorch network through coerce's physics layers (the directions of Tables 1
and 3 of the paper, on a small data set).

An MLP maps the pose θ to the cloth's local displacements d (normalized per component), so
that ``r̂ = r̃(θ) + frames(θ) d``. It is trained once without a prior (the vertex loss on r̂),
then fine-tuned from that baseline with each physics layer in the loss (the vertex loss on
``r* = layer(r̂)``). Printed: the test SqrtMSE (mm) of the network alone, of the baseline
followed by the postprocess, and of the network trained with the prior followed by it.

    coerce data generate --preset demo --out data/demo
    python crates/coerce-py/examples/train_mlp.py --data data/demo

Reads the data set's NumPy files directly (the format is documented in coerce-sim's data
module): ``mesh/rest_positions.npy``, ``mesh/faces.npy``, and per split ``theta.npy``,
``r_T.npy``, ``r_tilde.npy``, ``frames.npy``, ``d_local.npy``.
"""

import argparse
import copy
import os
import time

import numpy as np
import torch

import coerce_cloth as cc


def load_split(root, name):
    d = os.path.join(root, name)
    arrays = {k: np.load(os.path.join(d, f"{k}.npy")) for k in ("theta", "r_T", "r_tilde", "frames", "d_local")}
    return {k: torch.from_numpy(v) for k, v in arrays.items()}


class Mlp(torch.nn.Module):
    def __init__(self, dofs, n, width=256):
        super().__init__()
        self.n = n
        self.net = torch.nn.Sequential(
            torch.nn.Linear(dofs, width), torch.nn.ReLU(),
            torch.nn.Linear(width, width), torch.nn.ReLU(),
            torch.nn.Linear(width, 3 * n),
        )

    def forward(self, theta):
        return self.net(theta).view(-1, self.n, 3)


def r_hat(model, split, idx, sigma):
    d = model(split["theta"][idx]) * sigma
    # frames are row-major 3×3 per vertex with columns t1, t2, n: r = r̃ + F d
    return split["r_tilde"][idx] + torch.einsum("bvrc,bvc->bvr", split["frames"][idx], d)


def sqrt_mse_mm(r, t):
    return (1e3 * ((r - t) ** 2).sum(-1).mean(-1).sqrt()).mean().item()


def train(model, split, sigma, epochs, lr, layer=None, batch=8, seed=0):
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    g = torch.Generator().manual_seed(seed)
    n_train = split["theta"].shape[0]
    for epoch in range(epochs):
        for idx in torch.randperm(n_train, generator=g).split(batch):
            pred = r_hat(model, split, idx, sigma)
            out = pred if layer is None else layer(pred, idx)
            loss = ((out - split["r_T"][idx]) ** 2).sum(-1).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
    return model


@torch.no_grad()
def evaluate(model, split, sigma, post=None):
    idx = torch.arange(split["theta"].shape[0])
    pred = r_hat(model, split, idx, sigma)
    out = pred if post is None else post(pred, idx)
    return sqrt_mse_mm(out, split["r_T"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", required=True, help="a data folder of `coerce data generate`")
    ap.add_argument("--epochs", type=int, default=300, help="epochs of the baseline")
    ap.add_argument("--prior-epochs", type=int, default=20, help="epochs of each fine-tuning")
    ap.add_argument("--mu", type=float, default=0.1, help="μ of the quasistatic layer")
    ap.add_argument("--density", type=float, default=0.15, help="the data set's cloth density (kg/m²)")
    a = ap.parse_args()
    torch.manual_seed(0)
    torch.set_default_dtype(torch.float64)
    rest = np.load(os.path.join(a.data, "mesh/rest_positions.npy"))
    faces = np.load(os.path.join(a.data, "mesh/faces.npy"))
    train_set, test_set = load_split(a.data, "train"), load_split(a.data, "test")
    n, dofs = rest.shape[0], train_set["theta"].shape[1]
    sigma = train_set["d_local"].square().mean(dim=(0, 1)).sqrt().clamp_min(1e-4)

    t0 = time.time()
    base = train(Mlp(dofs, n), train_set, sigma, a.epochs, 1e-3)
    print(f"baseline: {a.epochs} epochs in {time.time() - t0:.0f} s")

    inext = cc.InextensibleProjection(rest, faces, eps=0.1, density=a.density)
    qs = cc.QuasistaticSolve(rest, faces, density=a.density, tolerance=1e-8)
    layers = {
        "inextensible (Table 1)": (lambda r, idx: inext(r), lambda r, idx: inext(r)),
        # warm starts keyed by example: training ids 0.., test ids offset so they never mix
        f"quasistatic μ = {a.mu} (Table 3)": (
            lambda r, idx: qs(r, a.mu, ids=idx.tolist()),
            lambda r, idx: qs(r, a.mu, ids=(100000 + idx).tolist()),
        ),
    }
    base_net = evaluate(base, test_set, sigma)
    for name, (in_loss, post) in layers.items():
        t0 = time.time()
        tuned = train(copy.deepcopy(base), train_set, sigma, a.prior_epochs, 3e-4, layer=in_loss)
        secs = time.time() - t0
        rows = [
            ("network (baseline)", base_net),
            ("postprocess only", evaluate(base, test_set, sigma, post)),
            ("trained with the prior + postprocess", evaluate(tuned, test_set, sigma, post)),
        ]
        print(f"\n{name}: test SqrtMSE (mm), fine-tuned {a.prior_epochs} epochs in {secs:.0f} s")
        for label, v in rows:
            print(f"  {label:40s} {v:8.2f}")


if __name__ == "__main__":
    main()
