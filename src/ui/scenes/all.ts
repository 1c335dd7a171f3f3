/** Every scene, in the lecture's order; the lab comes last. */
import type { Scene } from '../kit/scene';
import { splineScene } from './spline';
import { representationsScene } from './representations';
import { pathsScene } from './paths';
import { cubicScene } from './cubic';
import { constraintsScene } from './constraints';
import { hermiteScene } from './hermite';
import { blendingScene } from './blending';
import { continuityScene } from './continuity';
import { bezierScene } from './bezier';
import { bernsteinScene } from './bernstein';
import { summaryScene } from './summary';
import { labScene } from './lab';

export const SCENES: readonly Scene[] = [
  splineScene,
  representationsScene,
  pathsScene,
  cubicScene,
  constraintsScene,
  hermiteScene,
  blendingScene,
  continuityScene,
  bezierScene,
  bernsteinScene,
  summaryScene,
  labScene,
];

export function sceneById(id: string): Scene | undefined {
  return SCENES.find((s) => s.id === id);
}
