/**
 * The pieces of the 3D view (spaceView.ts) that its painter, its input and its words share: what
 * a figure gives (its handles and options), one view's canvas and buttons, and how points and
 * views are named.
 */
import type { Vec3 } from '../../math';
import { formatDecimal } from '../../math';
import type { ScreenPoint } from '../../render/camera3d';
import type { Pen } from '../../render/pen';
import type { DepthItem, DropPoint, SpaceFrame } from '../../render/space';
import { VIEW_AXIS_NAMES } from '../../render/space';
import type { HandleShape } from '../../render/shapes';
import type { Surface } from '../../render/surface';
import { h } from '../kit/dom';
import type { FigureTheme } from '../kit/figureTheme';
import type { BackdropCache } from './backdropCache';
import type { HandleFigure, NamedHandle } from './handleFigure';
import { createBackdropCache } from './backdropCache';
import type { SpaceViewId } from './spaceMoves';

export interface SpaceHandle extends NamedHandle {
  readonly position: Vec3;
  readonly color: string;
  readonly shape?: HandleShape;
  /** Named on the canvas only while hovered, focused or in hand (a figure with many handles). */
  readonly quiet?: boolean;
}

/** What a figure gives a 3D view (spaceView.ts lists them). */
export interface SpaceViewOptions extends HandleFigure<Vec3, SpaceHandle> {
  draw(pen: Pen, frame: SpaceFrame): void;
  marks?(frame: SpaceFrame): readonly DepthItem[];
  dropPoints?(): readonly DropPoint[];
  readonly theme?: FigureTheme;
  readonly threeViews?: boolean;
  onThreeViews?(on: boolean): void;
}

/** A point in three coordinates as the page writes it: "(1, 2.5, 0)". */
export const fmtPoint3 = (p: Vec3): string =>
  `(${formatDecimal(p[0])}, ${formatDecimal(p[1])}, ${formatDecimal(p[2])})`;

/** A view's name, drawn in its corner and read aloud. */
export const VIEW_NAMES: Readonly<Record<SpaceViewId, string>> = {
  main: '3D view',
  top: `Top (${VIEW_AXIS_NAMES.top.join(', ')})`,
  front: `Front (${VIEW_AXIS_NAMES.front.join(', ')})`,
  side: `Side (${VIEW_AXIS_NAMES.side.join(', ')})`,
};

/** One canvas of the view and its handle buttons. */
export interface Stage {
  readonly id: SpaceViewId;
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly layer: HTMLElement;
  surface?: Surface;
  readonly buttons: HTMLButtonElement[];
  /** What each button was last given, so a render writes only what changed. */
  readonly shown: {
    /** The handle given (an immutable object: a figure that keeps one keeps its button as is). */
    of?: SpaceHandle;
    label: string;
    name: string;
    transform: string;
    world: string;
    color: string;
  }[];
  /** The handles' screen points as last painted: what the pointer picks from. */
  screen: ScreenPoint[];
  /** The grid or ground as a bitmap while it stays the same (a drag of a point). */
  readonly backdrop: BackdropCache;
  /** The view's name in its corner, as a bitmap of its box. */
  readonly nameStamp: BackdropCache;
}

export function createStage(id: SpaceViewId, label: string, describedBy: string): Stage {
  const canvas = h('canvas', { class: 'plot-canvas space-canvas', 'aria-hidden': 'true' });
  const layer = h('div', { class: 'handle-layer' });
  const main = id === 'main';
  const element = h(
    'div',
    {
      class: `space-stage space-stage-${id}`,
      'data-view': id,
      role: 'group',
      'aria-label': main ? `${label}: 3D view` : `${label}: ${VIEW_NAMES[id]} view`,
      // The orbit view takes the keys that turn it; the draughtsman's views have none.
      tabindex: main ? 0 : undefined,
      'aria-describedby': main ? describedBy : undefined,
      title: main ? 'Drag to turn the view; arrow keys turn it, + and − zoom, 0 resets' : undefined,
    },
    canvas,
    layer,
  );
  return {
    id,
    element,
    canvas,
    layer,
    buttons: [],
    shown: [],
    screen: [],
    backdrop: createBackdropCache(),
    nameStamp: createBackdropCache(),
  };
}
