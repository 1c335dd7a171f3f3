/**
 * Where each canvas of a scene goes in its exported picture: as the page arranges them,
 * side by side where they stand side by side, but with the text between rows of canvases
 * (titles, legends, readouts) taken out, so the picture is only the drawings. Pure
 * arithmetic on boxes, tested in Node.
 */

/** A canvas as the page shows it: its box in viewport px, and its title if it has one. */
export interface LaidBox {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
  readonly caption?: string;
}

/** A box's place in the picture; `captionY` is the baseline of its title (if it has one). */
export interface Placed {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
  readonly captionY?: number;
}

export interface PictureLayout {
  readonly width: number;
  readonly height: number;
  /** One per box, in the order given. */
  readonly placed: readonly Placed[];
}

/** Space between two rows of canvases in the picture, in CSS px. */
export const ROW_GAP = 16;

/**
 * Rows are the boxes whose heights overlap on the page; each row keeps its boxes' offsets
 * from one another, rows follow each other `ROW_GAP` apart, and a row grows at the top
 * where a title needs `captionHeight` px the page had not left above its box.
 */
export function layoutPicture(boxes: readonly LaidBox[], captionHeight: number): PictureLayout {
  if (boxes.length === 0) return { width: 0, height: 0, placed: [] };
  const left = Math.min(...boxes.map((b) => b.left));
  const order = boxes.map((_, i) => i).sort((a, b) => boxes[a]!.top - boxes[b]!.top);
  const rows: number[][] = [];
  let rowBottom = -Infinity;
  for (const i of order) {
    const b = boxes[i]!;
    // A pixel of overlap is layout rounding, not two canvases side by side.
    if (rows.length && b.top < rowBottom - 1) {
      rows[rows.length - 1]!.push(i);
      rowBottom = Math.max(rowBottom, b.top + b.height);
    } else {
      rows.push([i]);
      rowBottom = b.top + b.height;
    }
  }
  const placed: Placed[] = new Array(boxes.length);
  let y = 0;
  let width = 0;
  for (const row of rows) {
    const top = Math.min(...row.map((i) => boxes[i]!.top));
    const room = Math.max(
      0,
      ...row.map((i) => (boxes[i]!.caption ? captionHeight - (boxes[i]!.top - top) : 0)),
    );
    let bottom = 0;
    for (const i of row) {
      const b = boxes[i]!;
      const at = {
        x: Math.round(b.left - left),
        y: Math.round(y + room + b.top - top),
        width: b.width,
        height: b.height,
      };
      placed[i] = b.caption ? { ...at, captionY: at.y - 6 } : at;
      bottom = Math.max(bottom, at.y + b.height);
      width = Math.max(width, at.x + b.width);
    }
    y = bottom + ROW_GAP;
  }
  return { width, height: y - ROW_GAP, placed };
}
