"""Label-quality metrics of one render against a high-spp reference (benchmarks/render_quality.py).

All in numpy + OpenCV, on linear float images:
- PSNR / SSIM on the foreground, with the reference's 99.9th percentile as the peak (shading is
  HDR: no fixed white), SSIM on luminance (Gaussian window, sigma 1.5, as Wang et al. 2004);
- label noise: rms of log S - log S_ref inside garments (luminance);
- texture leak: correlation of high-passed log S with high-passed log albedo inside garments;
- edge sharpness: high-pass energy of log S at albedo edges relative to the reference's there
  (> 1: steps or noise printed at seams; < 1: blurred), and the share of the reference's
  crease detail kept (projection of hp log S on hp log S_ref at creases; < 1: smeared).
"""

from __future__ import annotations

import cv2
import numpy as np

EPS = 1e-4          # floor for log S (shadowed pixels)
HP_SIGMA = 2.0      # high-pass = x - Gaussian(x, 2 px): texture-scale detail
LUMA = np.array([0.2126, 0.7152, 0.0722], np.float32)


def luma(x: np.ndarray) -> np.ndarray:
    return np.asarray(x, np.float32) @ LUMA


def high_pass(x: np.ndarray) -> np.ndarray:
    return x - cv2.GaussianBlur(x, (0, 0), HP_SIGMA)


def masks(alpha: np.ndarray, seg: np.ndarray, albedo: np.ndarray, normal: np.ndarray) -> dict[str, np.ndarray]:
    """Foreground, garment interior (2 px from any silhouette), albedo edges and creases."""
    fg = (alpha > 0.999) & (seg >= 1)
    kernel = np.ones((5, 5), np.uint8)
    garment = cv2.erode(((seg >= 2) & fg).astype(np.uint8), kernel).astype(bool)
    la = np.log(np.maximum(luma(albedo), EPS))
    grad_a = np.hypot(cv2.Sobel(la, cv2.CV_32F, 1, 0), cv2.Sobel(la, cv2.CV_32F, 0, 1))
    edges = cv2.dilate((grad_a > 0.5).astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool) & garment
    # Creases: normals turning fast (Sobel of each component), away from albedo edges.
    grad_n = sum(np.hypot(cv2.Sobel(normal[..., c], cv2.CV_32F, 1, 0), cv2.Sobel(normal[..., c], cv2.CV_32F, 0, 1))
                 for c in range(3))
    turn = np.percentile(grad_n[garment], 90) if garment.any() else np.inf
    creases = garment & ~edges & (grad_n > turn)
    return {"fg": fg, "garment": garment, "albedo_edges": edges, "creases": creases}


def psnr(x: np.ndarray, ref: np.ndarray, mask: np.ndarray) -> float:
    peak = float(np.percentile(ref[mask], 99.9))
    mse = float(np.mean((x[mask] - ref[mask]) ** 2))
    return 10 * np.log10(peak ** 2 / mse) if mse > 0 else float("inf")


def ssim(x: np.ndarray, ref: np.ndarray, mask: np.ndarray) -> float:
    a, b = luma(x), luma(ref)
    peak = float(np.percentile(b[mask], 99.9))
    c1, c2 = (0.01 * peak) ** 2, (0.03 * peak) ** 2

    def blur(z):
        return cv2.GaussianBlur(z, (0, 0), 1.5)

    ma, mb = blur(a), blur(b)
    va, vb, cov = blur(a * a) - ma * ma, blur(b * b) - mb * mb, blur(a * b) - ma * mb
    s = ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma ** 2 + mb ** 2 + c1) * (va + vb + c2))
    return float(s[mask].mean())


def corr(a: np.ndarray, b: np.ndarray) -> float:
    a, b = a - a.mean(), b - b.mean()
    den = float(np.sqrt((a * a).sum() * (b * b).sum()))
    return float((a * b).sum()) / den if den > 0 else 0.0


def label_metrics(shading: np.ndarray, image: np.ndarray, ref: dict[str, np.ndarray],
                  m: dict[str, np.ndarray]) -> dict[str, float]:
    """Every figure of the table for one render; `ref` holds the reference's passes."""
    fg, g = m["fg"], m["garment"]
    ls = np.log(np.maximum(luma(shading), EPS))
    lr = np.log(np.maximum(luma(ref["shading"]), EPS))
    la = np.log(np.maximum(luma(ref["albedo"]), EPS))
    hs, hr, ha = high_pass(ls), high_pass(lr), high_pass(la)
    out = {"psnr_S": psnr(shading, ref["shading"], fg), "ssim_S": ssim(shading, ref["shading"], fg),
           "psnr_I": psnr(image, ref["image"], fg), "ssim_I": ssim(image, ref["image"], fg),
           "logS_rms": float(np.sqrt(np.mean((ls[g] - lr[g]) ** 2))) if g.any() else float("nan"),
           "tex_corr": corr(hs[g], ha[g]) if g.any() else float("nan")}
    e, c = m["albedo_edges"], m["creases"]
    ref_e = float(np.sqrt(np.mean(hr[e] ** 2))) if e.any() else 0.0
    out["edge_energy"] = float(np.sqrt(np.mean(hs[e] ** 2))) / ref_e if ref_e > 0 else float("nan")
    ref_c = float((hr[c] ** 2).sum()) if c.any() else 0.0
    out["crease_kept"] = float((hs[c] * hr[c]).sum()) / ref_c if ref_c > 0 else float("nan")
    return out


def reference_metrics(ref: dict[str, np.ndarray], m: dict[str, np.ndarray]) -> dict[str, float]:
    """The reference's own texture leak (its residual noise and real geometry set the floor)."""
    g = m["garment"]
    hr = high_pass(np.log(np.maximum(luma(ref["shading"]), EPS)))
    ha = high_pass(np.log(np.maximum(luma(ref["albedo"]), EPS)))
    return {"tex_corr": corr(hr[g], ha[g]) if g.any() else float("nan")}
