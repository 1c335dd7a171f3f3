/** The scenes in the lecture's order (the lab last), as the arrow keys walk them. */
export const SCENE_ORDER = [
  'spline',
  'representations',
  'paths',
  'cubic',
  'constraints',
  'hermite',
  'blending',
  'continuity',
  'bezier',
  'bernstein',
  'summary',
  'practice',
  'lab',
] as const;

export type SceneId = (typeof SCENE_ORDER)[number];
