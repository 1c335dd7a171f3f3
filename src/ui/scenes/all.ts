/**
 * Every scene's code loaded up front, for the embed (one file by design), keyed by the
 * catalogue's ids: the record's type makes TypeScript refuse a scene the catalogue lacks,
 * or a catalogue entry with no code here. The app loads each scene lazily instead
 * (catalog.ts).
 */
import type { SceneDefinition } from '../kit/scene';
import type { SceneId } from './catalog';
import { scene as spline } from './spline';
import { scene as representations } from './representations';
import { scene as paths } from './paths';
import { scene as cubic } from './cubic';
import { scene as constraints } from './constraints';
import { scene as hermite } from './hermite';
import { scene as blending } from './blending';
import { scene as continuity } from './continuity';
import { scene as bezier } from './bezier';
import { scene as bernstein } from './bernstein';
import { scene as summary } from './summary';
import { scene as practice } from './practice';
import { scene as lab } from './lab';

const DEFINITIONS: Readonly<Record<SceneId, SceneDefinition>> = {
  spline,
  representations,
  paths,
  cubic,
  constraints,
  hermite,
  blending,
  continuity,
  bezier,
  bernstein,
  summary,
  practice,
  lab,
};

/** The code of the scene with this id, or undefined for an id the catalogue does not list. */
export function sceneDefinition(id: string): SceneDefinition | undefined {
  return Object.hasOwn(DEFINITIONS, id) ? DEFINITIONS[id as SceneId] : undefined;
}
