/**
 * The lecture's scenes, in the lecture's order (the lab last): the one place that holds a
 * scene's id, title and summary — what the header, the contents, the keyboard and the embed
 * need — and how to load its code. Each scene is its own chunk (dynamic `import()`), so
 * opening one scene, or the contents, loads only what that page needs. The single file
 * (`curves-lab.html`) inlines every chunk.
 *
 * `scenes/all.ts` holds the same scenes' code loaded up front, for the embed (one file by
 * design), keyed by these ids: TypeScript refuses it a scene this list lacks, or lacks one.
 */
import type { SceneCard, SceneDefinition } from '../kit/scene';

export interface SceneEntry extends SceneCard {
  /** The scene's code: fetched once, then cached by the module loader. */
  load(): Promise<SceneDefinition>;
}

const CATALOG = [
  {
    id: 'spline',
    title: 'The loftsman’s spline',
    summary:
      'Drag the ducks: a strip of wood through them is a natural cubic spline, C2 at every duck.',
    load: () => import('./spline').then((m) => m.scene),
  },
  {
    id: 'representations',
    title: 'Three ways to write a curve',
    summary:
      'A curve that is not a function: explicit y = f(x) fails, implicit f(x, y) = 0 is a level set, parametric (f(u), g(u)) traces it.',
    load: () => import('./representations').then((m) => m.scene),
  },
  {
    id: 'paths',
    title: 'Movement paths',
    summary: 'C1 segments in space and two darts riding them: constant dt against constant speed.',
    load: () => import('./paths').then((m) => m.scene),
  },
  {
    id: 'cubic',
    title: 'The cubic in the power basis',
    summary:
      'Edit the coefficients C (rows a, b, c, d); watch Q(t) = T·C and its velocity Q′(t) = T′·C.',
    load: () => import('./cubic').then((m) => m.scene),
  },
  {
    id: 'constraints',
    title: 'From constraints to a basis matrix',
    summary:
      'Pick four constraints; see each as a row of A, and M = A⁻¹ computed exactly in fractions.',
    load: () => import('./constraints').then((m) => m.scene),
  },
  {
    id: 'hermite',
    title: 'Hermite curves',
    summary:
      'Endpoints P1, P4 and tangents R1, R4; the blending functions and the live matrices T, M_h, G_h.',
    load: () => import('./hermite').then((m) => m.scene),
  },
  {
    id: 'blending',
    title: 'Blending functions',
    summary: 'Q(t) = B(t)·G as a weighted sum: the weights at t, and the point built tip to tail.',
    load: () => import('./blending').then((m) => m.scene),
  },
  {
    id: 'continuity',
    title: 'Continuity across segments',
    summary: 'Join two segments; enforce C0, G1, C1 or C2 and see the jumps in the derivatives.',
    load: () => import('./continuity').then((m) => m.scene),
  },
  {
    id: 'bezier',
    title: 'Bezier curves',
    summary: 'P1…P4, the control polygon and hull; G_h = M_hb·G_b and de Casteljau’s construction.',
    load: () => import('./bezier').then((m) => m.scene),
  },
  {
    id: 'bernstein',
    title: 'Bernstein polynomials',
    summary: 'Degree 1 to 16: partition of unity, symmetry, and the maximum of B_i at i/n.',
    load: () => import('./bernstein').then((m) => m.scene),
  },
  {
    id: 'summary',
    title: 'Summary',
    summary: 'The lecture’s points, each linked to its scene, with check-yourself questions.',
    load: () => import('./summary').then((m) => m.scene),
  },
  {
    id: 'practice',
    title: 'Practice',
    summary:
      'Generated exercises on every idea of the lecture, checked exactly, with worked solutions and the scene in the same state.',
    load: () => import('./practice').then((m) => m.scene),
  },
  {
    id: 'lab',
    title: 'Lab',
    summary:
      'Free play: one curve in any basis; switch bases and the shape stays while G is converted.',
    load: () => import('./lab').then((m) => m.scene),
  },
] as const satisfies readonly SceneEntry[];

/** The id of a scene the catalogue lists. */
export type SceneId = (typeof CATALOG)[number]['id'];

export const SCENE_CATALOG: readonly SceneEntry[] = CATALOG;

export function sceneEntry(id: string): SceneEntry | undefined {
  return SCENE_CATALOG.find((s) => s.id === id);
}
