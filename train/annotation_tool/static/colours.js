// The overlay colours (also used by the render worker, so no DOM here).

export const COLOURS = {
  canny: [255, 236, 64, 170],
  er: [255, 40, 40, 255],
  es: [40, 220, 255, 255],
};

// A distinct colour per region id (golden-angle hues), stable across photos and reloads.
export function regionColour(id) {
  const h = ((id * 137.508) % 360 + 360) % 360;
  const f = (n) => {
    const k = (n + h / 30) % 12;
    return Math.round(255 * (0.55 - 0.45 * Math.max(-1, Math.min(k - 3, 9 - k, 1))));
  };
  return [f(0), f(8), f(4)];
}
