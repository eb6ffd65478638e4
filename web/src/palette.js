// Every colour of the map, in one place. RGB triples, 0..255. The base canvas paints each cell with
// exactly one of these colours (or a belief grey between BELIEF_FREE and BELIEF_OCCUPIED), no blending.

export const COVERED = [44, 160, 44];            // an object cell the robot has seen (counts in the reward)

export const PALETTE = Object.freeze({
  covered: COVERED,
  beliefFree: [246, 246, 242],                   // measured, level 0 (p = 0): free
  beliefOccupied: [38, 38, 44],                  // measured, level 20 (p = 1): occupied
  // Never measured (fog of war): the true world, darkened.
  fogFree: [70, 78, 98],
  fogOccupied: [150, 84, 70],
  fogOutside: [34, 37, 48],
  fogHidden: [52, 57, 72],                       // never measured, with the truth hidden
  // Overlay (SVG) and 3D.
  path: [230, 85, 13],
  visited: [255, 255, 255],
  sensor: [255, 196, 0],
  chosen: [230, 85, 13],
  noScore: [150, 150, 150],                      // candidate of a policy that does not score nodes
  beliefVoxel: [120, 132, 150],                  // 3D: measured voxel with level > 10
  truthPoint: [200, 90, 70],                     // 3D: true occupied voxel
  background3d: [248, 249, 251],
});

// Belief level 0..20 → grey level (light = free).
export function beliefGrey(level) {
  const t = level / 20;
  const a = PALETTE.beliefFree, b = PALETTE.beliefOccupied;
  return [
    Math.round(a[0] + (b[0] - a[0]) * t),
    Math.round(a[1] + (b[1] - a[1]) * t),
    Math.round(a[2] + (b[2] - a[2]) * t),
  ];
}

// Candidate score ramp (low → high): a perceptual blue → yellow ramp (viridis-like stops).
const RAMP = [
  [68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37],
];
export function rampColor(t) {
  if (!Number.isFinite(t)) t = 0;
  t = Math.max(0, Math.min(1, t)) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(t));
  const f = t - i;
  const a = RAMP[i], b = RAMP[i + 1];
  return [0, 1, 2].map((c) => Math.round(a[c] + (b[c] - a[c]) * f));
}
export const RAMP_STOPS = RAMP;

export const css = (rgb, alpha = 1) => (alpha === 1 ? `rgb(${rgb[0]},${rgb[1]},${rgb[2]})` : `rgba(${rgb[0]},${rgb[1]},${rgb[2]},${alpha})`);

// Policy line colours for the curves (categorical, readable on white).
export const SERIES_COLORS = [
  '#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f',
  '#bcbd22', '#17becf', '#393b79', '#ad494a', '#637939', '#843c39', '#7b4173', '#3182bd',
];
