/** What a figure gives a plane, and what the plane gives back. */
import type { Vec2 } from '../../../math';
import type { Camera } from '../../../render/camera';
import type { HandleMark } from '../../../render/handles';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import type { FigureTheme } from '../../kit/figureTheme';

export interface PlaneHandle extends HandleMark {
  /** Short name drawn beside it and read aloud ("P1", "R4", "duck 3"). */
  readonly label: string;
  /** Accessible name; defaults to "label at (x, y)". */
  readonly description?: string;
}

export interface PlaneOptions {
  /** Accessible name of the figure. */
  readonly label: string;
  /** The handles as they are now. */
  handles(): readonly PlaneHandle[];
  /** Moves handle `index` to world point `to` (already rounded to the view's precision). */
  moveHandle(index: number, to: Vec2): void;
  /** Called when a drag starts; the returned function undoes the drag (Escape). */
  beginDrag?(index: number): (() => void) | void;
  /** Draws the figure's content between the grid and the handles. */
  draw(pen: Pen, camera: Camera, theme: Theme): void;
  /** World points the view must show when it fits. */
  fitPoints(): readonly Vec2[];
  /** What the live region says after a move ("P1 moved to (2, 3)"). */
  announce?(index: number): string;
  /**
   * The figure's text alternative: its geometry (and Q(t)) in words. Defaults to the
   * handles and their positions.
   */
  describe?(): string;
  /** Draw the grid (default true). */
  readonly grid?: boolean;
  /** The theme to draw with: the scene's (SceneContext.theme). */
  readonly theme: FigureTheme;
  /** A title for the picture in an export, where the page titles it apart from its neighbours. */
  readonly caption?: string;
}

export interface Plane {
  /** The stage: canvas, handle buttons and the fit button. Put it in a figure. */
  readonly element: HTMLElement;
  /** The live region; place it anywhere in the figure. */
  readonly live: HTMLElement;
  /** The text alternative (inside `element`), polite, rewritten on release or after a pause. */
  readonly description: HTMLElement;
  /** Draws now (call from the figure's store frame). */
  render(): void;
  /** Draws in the next frame (camera or settings changed). */
  requestRender(): void;
  fit(): void;
  /**
   * The figure changed which points it shows (a new basis, new constraints): refits the view
   * if one of them is off the canvas; otherwise just draws, the picture staying where it was.
   */
  keepInView(): void;
  camera(): Camera | undefined;
  /** Draws the whole picture onto another pen (exports). */
  drawTo(pen: Pen, width: number, height: number): void;
  destroy(): void;
}

/** Which handle is in hand and which hovered or focused (-1: none), shared by the pieces. */
export interface HandleFocus {
  active: number;
  hovered: number;
}
