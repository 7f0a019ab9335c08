// Details the generator embeds (format cornerfold-detail/1, docs/formats.md) and the
// names of the built-in library (public/library/NAME.detail.json).

export const LIBRARY = ['parapet', 'eave', 'insulated-wall-corner', 'plinth', 'ridge', 'uniform-layer'];

/**
 * A uniform layer of thickness t drawn at θ = 90° (detail frame of docs/ALGORITHM.md:
 * axis 1 along +x, axis 2 along −y, building in the wedge x > 0, y < 0): one directed
 * contour from the axis-1 free end (L, t) round the outside to the axis-2 free end
 * (−t, −L): a segment parallel to axis 1 at distance t, one parallel to axis 2 at
 * distance t. The template of §5.3 turns it to any θ (the second parallel set rotates
 * with axis 2), so it stays a layer at distance t from both axes.
 */
export function uniformLayer(t, freeEnd) {
  return {
    format: 'cornerfold-detail/1',
    name: `layer-${t}`,
    units: 'm',
    theta_deg: 90,
    contours: [
      {
        name: 'envelope',
        points: [
          [freeEnd, t],
          [-t, t],
          [-t, -freeEnd],
        ],
        segments: [{ orientation: '=' }, { orientation: '|' }],
      },
    ],
  };
}
