/**
 * A plane's picture: the grid (or a plain background), the figure's own drawing, the handles
 * (render/handles.ts); on screen also the buttons moved onto the handles and the words brought
 * up to date. The same paint serves the exports (registered as the canvas's painter).
 */
import { axisNameBoxes, drawGrid } from '../../../render/drawGrid';
import { drawPlaneHandles } from '../../../render/handles';
import type { Pen } from '../../../render/pen';
import type { Surface } from '../../../render/surface';
import { registerFigurePart } from '../../kit/exportSources';
import type { FigureTheme } from '../../kit/figureTheme';
import { textWidth } from '../../kit/textWidth';
import type { GridCache } from './gridCache';
import type { HandleButtons } from './handleButtons';
import type { HandleFocus, PlaneHandle, PlaneOptions } from './types';
import type { PlaneView } from './view';
import type { PlaneWords } from './words';

export interface PlanePainter {
  /** Draws now (call from the figure's store frame). */
  render(): void;
  /** Draws in the next frame (camera or settings changed). */
  requestRender(): void;
  /** Draws the whole picture onto another pen (exports). */
  drawTo(pen: Pen, width: number, height: number): void;
  destroy(): void;
}

export interface PainterParts {
  readonly options: Pick<PlaneOptions, 'handles' | 'draw' | 'grid'>;
  readonly theme: FigureTheme;
  readonly canvas: HTMLCanvasElement;
  readonly surface: Surface;
  readonly view: PlaneView;
  readonly grid: GridCache;
  readonly buttons: HandleButtons;
  readonly words: PlaneWords;
  readonly focus: HandleFocus;
  /** A title for the picture in an export (PlaneOptions.caption). */
  readonly caption?: string;
}

export function createPainter(parts: PainterParts): PlanePainter {
  const { options, theme, canvas, surface, view, focus } = parts;

  /** The picture at `width` × `height` px; `screen` is the canvas's own context, if it is that. */
  function paint(
    pen: Pen,
    width: number,
    height: number,
    handles: readonly PlaneHandle[],
    screen?: CanvasRenderingContext2D,
  ): void {
    const c = view.cameraFor(width, height);
    const th = theme.current();
    // The stroke scale in use, for tests and for authors checking the projector setting.
    const scale = String(th.strokeScale);
    if (canvas.dataset.strokeScale !== scale) canvas.dataset.strokeScale = scale;
    if (options.grid !== false) {
      if (screen) parts.grid.draw(screen, c, th);
      else drawGrid(pen, c, th);
    } else {
      pen.fillStyle = th.background;
      pen.fillRect(0, 0, width, height);
    }
    options.draw(pen, c, th);
    // Names keep off the axis names and inside the canvas (render/labelPlacement.ts).
    const avoid = options.grid !== false ? axisNameBoxes(c, th) : [];
    drawPlaneHandles(pen, c, th, handles, { ...focus, width, height, avoid, measure: textWidth });
  }

  function render(): void {
    if (!view.camera()) return;
    view.settle();
    const pen = surface.begin();
    pen.clearRect(0, 0, surface.width, surface.height);
    const handles = options.handles();
    paint(pen, surface.width, surface.height, handles, pen);
    parts.buttons.sync(handles, view.camera());
    parts.words.painted(focus.active !== -1);
  }

  const caption = parts.caption;
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw: (pen) => paint(pen, surface.width, surface.height, options.handles()),
    caption: caption === undefined ? undefined : () => caption,
  });

  let frame = 0;
  return {
    render,
    requestRender() {
      if (!frame) frame = requestAnimationFrame(() => ((frame = 0), render()));
    },
    drawTo: (pen, width, height) => paint(pen, width, height, options.handles()),
    destroy: () => cancelAnimationFrame(frame),
  };
}
