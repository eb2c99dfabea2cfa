"""Plots of campaign results (matplotlib, Agg backend: no display needed).

- ``dispersion``: landing/impact points (north/east of the template's start) with confidence
  ellipses of a bivariate normal fitted to them (sample mean and covariance; the ellipse of
  probability p is where the Mahalanobis distance squared is the chi-square(2) quantile
  -2 ln(1 - p)).
- ``histograms``: one histogram per numeric metric (successful runs).
- ``success_rate``: the fraction of successful runs against a parameter (equal-width bins of a
  numeric parameter, or each value of a string one), with 95 % Wilson score intervals.
"""
import math

import numpy as np


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def confidence_ellipse(x, y, probability):
    """(centre (2,), half-axes (2,), angle_rad of the first axis from +x) of the ellipse holding
    `probability` of a bivariate normal with the sample mean and covariance of (x, y)."""
    pts = np.column_stack([x, y])
    centre = pts.mean(axis=0)
    cov = np.cov(pts, rowvar=False)
    values, vectors = np.linalg.eigh(cov)
    k2 = -2.0 * math.log(1.0 - probability)
    half_axes = np.sqrt(np.maximum(values, 0.0) * k2)
    angle = math.atan2(vectors[1, 0], vectors[0, 0])
    return centre, half_axes, angle


def dispersion(df, out_file, prefix="impact", probabilities=(0.5, 0.95), title=None):
    """Scatter of the landing/impact points of the runs that landed, east (x) against north (y),
    with the confidence ellipses. @return the number of points plotted."""
    plt = _pyplot()
    from matplotlib.patches import Ellipse
    landed = df[f"{prefix}_landed"].astype(str).str.lower().isin(["true", "1", "1.0"]) \
        if df[f"{prefix}_landed"].dtype == object else df[f"{prefix}_landed"].fillna(False).astype(bool)
    d = df[landed & df[f"{prefix}_north_m"].notna()]
    e, n = d[f"{prefix}_east_m"].to_numpy(float), d[f"{prefix}_north_m"].to_numpy(float)
    fig, ax = plt.subplots(figsize=(6.5, 6))
    ax.plot([0], [0], "k^", label="start")
    ax.plot(e, n, "o", ms=4, alpha=0.7, label=f"{prefix} points ({len(e)} of {len(df)} runs)")
    if len(e) >= 3:
        for p, style in zip(probabilities, ("-", "--", ":", "-.")):
            c, axes, ang = confidence_ellipse(e, n, p)
            ax.add_patch(Ellipse(c, 2 * axes[0], 2 * axes[1], angle=math.degrees(ang), fill=False,
                                 ls=style, color="C3", label=f"{p:.0%} ellipse"))
        ax.plot([e.mean()], [n.mean()], "C3+", ms=12, label="mean")
    ax.set_xlabel("east of the start [m]")
    ax.set_ylabel("north of the start [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title or "landing / impact dispersion")
    fig.tight_layout()
    fig.savefig(out_file, dpi=110)
    plt.close(fig)
    return len(e)


def histograms(df, columns, out_file, bins=20, title=None):
    """One histogram per column (runs with status ok, finite values). @return columns plotted."""
    plt = _pyplot()
    ok = df[df["status"] == "ok"]
    cols = [c for c in columns if c in ok and np.isfinite(ok[c].astype(float)).any()]
    if not cols:
        return []
    ncol = min(3, len(cols))
    nrow = math.ceil(len(cols) / ncol)
    fig, axs = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.2 * nrow), squeeze=False)
    for ax, c in zip(axs.flat, cols):
        v = ok[c].astype(float).to_numpy()
        v = v[np.isfinite(v)]
        ax.hist(v, bins=bins, color="C0", alpha=0.8)
        ax.set_title(f"{c} (n={len(v)}, mean {v.mean():.4g})", fontsize=9)
        ax.grid(True, alpha=0.3)
    for ax in list(axs.flat)[len(cols):]:
        ax.axis("off")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out_file, dpi=110)
    plt.close(fig)
    return cols


def wilson_interval(successes, n, z=1.959963984540054):
    """95 % Wilson score interval (low, high) of a proportion."""
    if n == 0:
        return (float("nan"), float("nan"))
    p = successes / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (c - h, c + h)


def success_table(df, parameter, success, bins=8):
    """Rows (label, centre or value, n, successes, rate, low, high) of the success rate against a
    parameter; a failed run (status not ok) counts as no success."""
    s = df[success].astype(str).str.lower().isin(["true", "1", "1.0"]) & (df["status"] == "ok")
    x = df[parameter]
    rows = []
    if x.dtype == object or x.nunique() <= 3:
        for v in sorted(x.dropna().unique(), key=str):
            sel = x == v
            n, k = int(sel.sum()), int(s[sel].sum())
            rows.append((str(v), v, n, k, k / n if n else float("nan"), *wilson_interval(k, n)))
        return rows
    xv = x.astype(float).to_numpy()
    edges = np.linspace(np.nanmin(xv), np.nanmax(xv), bins + 1)
    idx = np.clip(np.digitize(xv, edges) - 1, 0, bins - 1)
    for b in range(bins):
        sel = idx == b
        n, k = int(sel.sum()), int(s[sel].sum())
        if n:
            rows.append((f"{edges[b]:.3g}..{edges[b + 1]:.3g}", 0.5 * (edges[b] + edges[b + 1]), n, k,
                         k / n, *wilson_interval(k, n)))
    return rows


def success_rate(df, parameter, success, out_file, bins=8, title=None):
    """Plot the success rate against a parameter. @return success_table's rows."""
    plt = _pyplot()
    rows = success_table(df, parameter, success, bins)
    fig, ax = plt.subplots(figsize=(6.5, 4))
    if rows:
        numeric = not isinstance(rows[0][1], str)
        xs = [r[1] for r in rows] if numeric else list(range(len(rows)))
        rate = np.array([r[4] for r in rows])
        lo = np.array([r[5] for r in rows])
        hi = np.array([r[6] for r in rows])
        ax.errorbar(xs, rate, yerr=[np.maximum(rate - lo, 0.0), np.maximum(hi - rate, 0.0)],
                    fmt="o-" if numeric else "o",
                    capsize=3)
        for x, r in zip(xs, rows):
            ax.annotate(f"n={r[2]}", (x, r[4]), textcoords="offset points", xytext=(0, 6), fontsize=7,
                        ha="center")
        if not numeric:
            ax.set_xticks(xs, [r[0] for r in rows])
    ax.set_ylim(-0.05, 1.1)
    ax.set_xlabel(parameter)
    ax.set_ylabel(f"{success} rate (95 % Wilson)")
    ax.grid(True, alpha=0.3)
    ax.set_title(title or f"{success} against {parameter}")
    fig.tight_layout()
    fig.savefig(out_file, dpi=110)
    plt.close(fig)
    return rows


def plot_all(df, campaign, out_dir):
    """Every plot that fits the campaign's metrics into out_dir. @return the files written."""
    import pathlib
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    numeric_metrics = []
    success_cols = []
    for m in campaign.metrics:
        if m.type == "impact_point":
            f = out / f"dispersion_{m.name}.png"
            dispersion(df, f, prefix=m.name, title=f"{campaign.name}: {m.name} points")
            written.append(f)
        elif m.type == "mission_completed":
            success_cols.append(m.name)
        elif m.name in df and df[m.name].dtype != object and df[m.name].dtype != bool:
            numeric_metrics.append(m.name)
    if numeric_metrics:
        f = out / "histograms.png"
        if histograms(df, numeric_metrics, f, title=campaign.name):
            written.append(f)
    for s in success_cols:
        for p in campaign.parameters:
            if p.name in df and p.kind != "value":
                f = out / f"success_{s}_vs_{p.name.replace(':', '_').replace('.', '_')}.png"
                success_rate(df, p.name, s, f)
                written.append(f)
    return written
