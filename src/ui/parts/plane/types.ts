/** What a figure gives a plane, and what the plane gives back. */
import type { Vec2 } from '../../../math';
import type { Camera } from '../../../render/camera';
import type { HandleMark } from '../../../render/handles';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import type { FigureTheme } from '../../kit/figureTheme';
import type { HandleFigure, HandleView, NamedHandle } from '../handleFigure';

export interface PlaneHandle extends HandleMark, NamedHandle {}

export interface PlaneOptions extends HandleFigure<Vec2, PlaneHandle> {
  /** Draws the figure's content between the grid and the handles. */
  draw(pen: Pen, camera: Camera, theme: Theme): void;
  /** Draw the grid (default true). */
  readonly grid?: boolean;
  /** The theme to draw with: the scene's (SceneContext.theme). */
  readonly theme: FigureTheme;
  /** A title for the picture in an export, where the page titles it apart from its neighbours. */
  readonly caption?: string;
}

export interface Plane extends HandleView {
  camera(): Camera | undefined;
  /** Draws the whole picture onto another pen (exports). */
  drawTo(pen: Pen, width: number, height: number): void;
}

/** Which handle is in hand and which hovered or focused (-1: none), shared by the pieces. */
export interface HandleFocus {
  active: number;
  hovered: number;
}
