/**
 * A Pen for tests of src/render: it draws nothing and records every call and every style set,
 * in order, so a test can assert what a drawing function would put on a canvas (which marks,
 * where, in which colour) in Node. Shared by the tests of render functions.
 *
 *   const pen = recordingPen();
 *   drawHandleLabel(pen, theme, mark, [10, 20], 400);
 *   pen.calls('fillText')   // [{ op: 'fillText', args: ['P1', 20, 14], style: {...} }, …]
 */
import type { Pen } from '../../src/render/pen';

/** A method call, with the style the pen had at that moment. */
export interface PenCall {
  readonly op: string;
  readonly args: readonly unknown[];
  readonly style: Readonly<PenStyle>;
}

/** A style property set (`pen.fillStyle = '#fff'`). */
export interface PenSet {
  readonly op: 'set';
  readonly name: keyof PenStyle;
  readonly value: unknown;
}

/** The pen's style: its properties (not its methods), and the line dash. */
type PenStyle = {
  -readonly [K in keyof Pen as Pen[K] extends (...args: never[]) => unknown ? never : K]: Pen[K];
} & { lineDash: readonly number[] };

export interface RecordingPen extends Pen {
  /** Everything in order: calls and style sets. */
  readonly log: readonly (PenCall | PenSet)[];
  /** The calls of one method (or all calls), in order. */
  calls(op?: string): PenCall[];
}

const DEFAULT_STYLE: PenStyle = {
  lineWidth: 1,
  strokeStyle: '#000000',
  fillStyle: '#000000',
  font: '10px sans-serif',
  textAlign: 'start',
  textBaseline: 'alphabetic',
  lineCap: 'butt',
  lineJoin: 'miter',
  globalAlpha: 1,
  lineDash: [],
};

const METHODS = [
  'beginPath',
  'closePath',
  'moveTo',
  'lineTo',
  'arc',
  'rect',
  'fill',
  'stroke',
  'fillRect',
  'fillText',
] as const;

export function recordingPen(): RecordingPen {
  const log: (PenCall | PenSet)[] = [];
  let style: PenStyle = { ...DEFAULT_STYLE };
  const stack: PenStyle[] = [];
  const record = (op: string, args: unknown[]): void => {
    log.push({ op, args, style: { ...style } });
  };
  const pen: Record<string, unknown> = {
    log,
    calls: (op?: string) =>
      log.filter((e): e is PenCall => e.op !== 'set' && (op === undefined || e.op === op)),
    save() {
      stack.push({ ...style });
      record('save', []);
    },
    restore() {
      style = stack.pop() ?? style;
      record('restore', []);
    },
    setLineDash(dash: number[]) {
      style.lineDash = [...dash];
      record('setLineDash', [dash]);
    },
  };
  for (const m of METHODS) pen[m] = (...args: unknown[]) => record(m, args);
  for (const name of Object.keys(DEFAULT_STYLE) as (keyof PenStyle)[]) {
    if (name === 'lineDash') continue;
    Object.defineProperty(pen, name, {
      get: () => style[name],
      set: (value: unknown) => {
        (style as Record<string, unknown>)[name] = value;
        log.push({ op: 'set', name, value });
      },
    });
  }
  return pen as unknown as RecordingPen;
}
