/**
 * The slice of Canvas2D our drawing code speaks to. A canvas context satisfies
 * it; so can a recording context (tests) or an SVG writer (export).
 */
export type Pen = Pick<
  CanvasRenderingContext2D,
  | 'save'
  | 'restore'
  | 'beginPath'
  | 'closePath'
  | 'moveTo'
  | 'lineTo'
  | 'arc'
  | 'rect'
  | 'fill'
  | 'stroke'
  | 'fillRect'
  | 'fillText'
  | 'setLineDash'
  | 'lineWidth'
  | 'strokeStyle'
  | 'fillStyle'
  | 'font'
  | 'textAlign'
  | 'textBaseline'
  | 'lineCap'
  | 'lineJoin'
  | 'globalAlpha'
>;

/**
 * A label's width in CSS px in a CSS font. The Pen does not measure (an SVG writer cannot), so
 * drawing that fits labels to the view is handed a measurer by the page.
 */
export type TextWidth = (text: string, font: string) => number;
