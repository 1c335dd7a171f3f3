/**
 * What a figure with draggable handles gives its view and what the view gives back, the same in
 * the plane (plane/types.ts, V = Vec2) and in space (spaceStage.ts and spaceView.ts, V = Vec3).
 */

/** A handle's names. */
export interface NamedHandle {
  /** Short name drawn beside it and read aloud ("P1", "R4", "duck 3"). */
  readonly label: string;
  /** Accessible name; defaults to "label at (x, y)", or "(x, y, z)" in space. */
  readonly description?: string;
}

/** What a figure gives its view: its handles `H` at points `V`, and what moving one means. */
export interface HandleFigure<V, H> {
  /** Accessible name of the figure. */
  readonly label: string;
  /** The handles as they are now. */
  handles(): readonly H[];
  /** Moves handle `index` to world point `to` (already rounded to the view's precision). */
  moveHandle(index: number, to: V): void;
  /** Called when a drag starts; the returned function undoes the drag (Escape). */
  beginDrag?(index: number): (() => void) | void;
  /** World points the view must show when it fits. */
  fitPoints(): readonly V[];
  /** What the live region says after a move ("P1 moved to (2, 3)"). */
  announce?(index: number): string;
  /**
   * The figure's text alternative: its geometry (and Q(t)) in words. Defaults to the
   * handles and their positions.
   */
  describe?(): string;
}

/** What a view gives back to its figure. */
export interface HandleView {
  /** The stage: canvases, handle buttons and the view's controls. Put it in a figure. */
  readonly element: HTMLElement;
  /** The live region; place it anywhere in the figure. */
  readonly live: HTMLElement;
  /** The text alternative (inside `element`), polite, rewritten on release or after a pause. */
  readonly description: HTMLElement;
  /** Draws now (call from the figure's store frame). */
  render(): void;
  /** Draws in the next frame (camera or settings changed). */
  requestRender(): void;
  /** Frames the whole figure. */
  fit(): void;
  /**
   * The figure changed which points it shows (a new basis, new constraints): refits the view
   * if one of them is off the canvas; otherwise just draws, the picture staying where it was.
   */
  keepInView(): void;
  destroy(): void;
}
