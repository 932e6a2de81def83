"""The goal figures, table and plot of benchmarks/render_quality.py (from its summary rows)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

COLUMNS = [("spp", "spp", "{:d}"), ("images_per_hour", "images/h", "{:.0f}"), ("seconds", "s/image", "{:.2f}"),
           ("psnr_S", "PSNR S", "{:.2f}"), ("ssim_S", "SSIM S", "{:.3f}"), ("psnr_I", "PSNR I", "{:.2f}"),
           ("ssim_I", "SSIM I", "{:.3f}"), ("logS_rms", "rms log S", "{:.3f}"), ("tex_corr", "tex corr", "{:+.3f}"),
           ("edge_energy", "edge energy", "{:.2f}"), ("crease_kept", "crease kept", "{:.2f}")]


def _rows(summary, mode, source=""):
    return sorted((s for s in summary if s["mode"] == mode and s["source"] == source), key=lambda s: s["spp"])


def sources(summary) -> list[str]:
    return sorted({s["source"] for s in summary if s["mode"] == "denoised"})


def better_source(summary) -> str:
    """The variant with the lower label noise, averaged over the sample counts both were run at."""
    return min(sources(summary), key=lambda src: np.mean([s["logS_rms"] for s in _rows(summary, "denoised", src)]))


def reference_floor(plain) -> float:
    """The label noise every setting shares: the reference's own noise (and any bias), as a variance.

    At high sample counts Monte Carlo noise falls as 1/spp in variance, so the two highest
    plain settings give rms² = a / spp + b and b is what the reference adds to every row
    (a 1024-spp reference has about half of plain 512's variance). Lower settings are left
    out: log S of a very noisy render has heavier tails than 1/spp. b >= 0."""
    if len(plain) < 2:
        return 0.0
    (s0, r0), (s1, r1) = [(float(r["spp"]), float(r["logS_rms"])) for r in plain[-2:]]
    return max((r1 ** 2 * s1 - r0 ** 2 * s0) / (s1 - s0), 0.0)


def _own(rms: float, floor: float) -> float:
    """A row's label noise with the reference's share removed (>= 0)."""
    return float(np.sqrt(max(rms ** 2 - floor, 0.0)))


def goals(summary) -> dict:
    """Speed-up at equal shading PSNR, and label noise at equal time, plain vs the better variant."""
    plain = _rows(summary, "plain")
    src = better_source(summary)
    den = _rows(summary, "denoised", src)
    top = plain[-1]
    reach = [d for d in den if d["psnr_S"] >= top["psnr_S"]]
    out = {"better_source": src, "plain_top_spp": top["spp"], "plain_top_psnr_S": top["psnr_S"],
           "plain_top_images_per_hour": top["images_per_hour"],
           "per_source_mean_logS_rms": {s: float(np.mean([d["logS_rms"] for d in _rows(summary, "denoised", s)]))
                                        for s in sources(summary)}}
    if reach:
        best = max(reach, key=lambda d: d["images_per_hour"])
        out.update(equal_quality_spp=best["spp"], equal_quality_psnr_S=best["psnr_S"],
                   speedup_at_equal_quality=best["images_per_hour"] / top["images_per_hour"])
    else:
        out.update(equal_quality_spp=None, speedup_at_equal_quality=None,
                   best_denoised_psnr_S=max(d["psnr_S"] for d in den))
    # Equal time: each denoised setting against the plain setting whose time is nearest at or
    # above it (plain gets at least as much time: the comparison favours plain); then at exactly
    # the denoised setting's time, plain's label noise interpolated in log-log between its
    # settings (noise ~ time^-1/2), also with the reference's own noise removed from both
    # (reference_floor): the ratio the labels themselves have.
    floor = reference_floor(plain)
    out["reference_floor_rms"] = float(np.sqrt(floor))
    lt = np.log([p["seconds"] for p in plain])
    lr = np.log([p["logS_rms"] for p in plain])
    equal_time = []
    for d in den:
        slower = [p for p in plain if p["seconds"] >= d["seconds"]]
        if not slower:
            continue
        p = min(slower, key=lambda p: p["seconds"])
        e = {"denoised_spp": d["spp"], "plain_spp": p["spp"], "denoised_s": d["seconds"],
             "plain_s": p["seconds"], "noise_ratio": p["logS_rms"] / d["logS_rms"]}
        t = np.log(d["seconds"])
        if t >= lt[0]:
            p_rms = float(np.exp(np.interp(t, lt, lr)))
            own = _own(d["logS_rms"], floor)
            e.update(plain_rms_at_equal_time=p_rms, noise_ratio_interpolated=p_rms / d["logS_rms"],
                     noise_ratio_own=_own(p_rms, floor) / own if own > 0 else float("inf"))
        equal_time.append(e)
    out["equal_time"] = equal_time
    return out


def _table(rows, title) -> list[str]:
    head = "| " + " | ".join(h for _, h, _ in COLUMNS) + " |"
    lines = [f"**{title}**", "", head, "|" + "---|" * len(COLUMNS)]
    for r in rows:
        cells = []
        for k, _, fmt in COLUMNS:
            v = r.get(k, float("nan"))
            cells.append(fmt.format(v) if isinstance(v, (int, np.integer)) or np.isfinite(v) else "–")
        lines.append("| " + " | ".join(cells) + " |")
    return lines + [""]


def table_md(summary, g, meta) -> str:
    lines = [f"# Render quality vs throughput ({meta['config']}, {meta['resolution']}², "
             f"{len(meta['scenes'])} scenes, reference {meta['ref_spp']} spp, {meta['cpu_count']} CPUs, "
             f"device {meta['render_device']}, {meta['wall_s'] / 60:.0f} min)", ""]
    ref = _rows(summary, "reference")
    if ref:
        lines += [f"Reference texture leak (tex corr of the {ref[0]['spp']}-spp render itself): "
                  f"{ref[0]['tex_corr']:+.3f}", ""]
    lines += _table(_rows(summary, "plain"), "plain (render.denoise: none)")
    for src in sources(summary):
        lines += _table(_rows(summary, "denoised", src), f"denoised, source = {src}")
    lines += [f"Better variant (lower mean rms log S): **{g['better_source']}** "
              f"({', '.join(f'{k} {v:.3f}' for k, v in g['per_source_mean_logS_rms'].items())}).", ""]
    if g["speedup_at_equal_quality"] is not None:
        lines.append(f"Equal quality: denoised {g['equal_quality_spp']} spp reaches shading PSNR "
                     f"{g['equal_quality_psnr_S']:.2f} dB ≥ plain {g['plain_top_spp']} spp "
                     f"({g['plain_top_psnr_S']:.2f} dB) at **{g['speedup_at_equal_quality']:.1f}×** the images/hour.")
    else:
        lines.append(f"Equal quality: no denoised setting reaches plain {g['plain_top_spp']} spp's shading PSNR "
                     f"({g['plain_top_psnr_S']:.2f} dB; best denoised {g['best_denoised_psnr_S']:.2f} dB).")
    for e in g["equal_time"]:
        extra = ""
        if "noise_ratio_interpolated" in e:
            extra = (f"; against plain interpolated to the same time {e['noise_ratio_interpolated']:.1f}×, "
                     f"without the reference's own noise {e['noise_ratio_own']:.1f}×")
        lines.append(f"Equal time: denoised {e['denoised_spp']} spp ({e['denoised_s']:.2f} s) vs plain "
                     f"{e['plain_spp']} spp ({e['plain_s']:.2f} s): label noise **{e['noise_ratio']:.1f}×** lower"
                     f"{extra}.")
    if "reference_floor_rms" in g:
        lines += ["", f"The reference's own noise (rms² = a/spp + b through plain's two highest settings): rms "
                      f"{g['reference_floor_rms']:.3f} in log S, inside every row's label noise."]
    return "\n".join(lines) + "\n"


def plot(summary, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.ticker
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    series = [("plain", "", "plain")] + [("denoised", s, f"denoised ({s})") for s in sources(summary)]
    for ax, key, label in ((axes[0], "psnr_S", "shading PSNR vs reference (dB)"),
                           (axes[1], "logS_rms", "label noise: rms log S − log S_ref")):
        for mode, src, name in series:
            rows = _rows(summary, mode, src)
            x = [r["images_per_hour"] for r in rows]
            ax.plot(x, [r[key] for r in rows], "o-", label=name)
            for r, xi in zip(rows, x):
                ax.annotate(str(r["spp"]), (xi, r[key]), fontsize=7, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())   # minor labels overlap
        ax.set_xlabel("images / hour (log)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[1].set_yscale("log")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
