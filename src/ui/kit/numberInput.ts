/**
 * Reading a number a person typed: decimals (comma or point), fractions such as
 * 1/3, a leading minus or Unicode minus. Refusals say why, politely.
 */

/** Magnitudes past this are clamped: beyond it the picture says nothing useful. */
export const MAX_MAGNITUDE = 1e6;

export type ParsedNumber =
  | { readonly ok: true; readonly value: number; readonly clamped: boolean }
  | { readonly ok: false; readonly message: string };

export function parseNumber(text: string, max = MAX_MAGNITUDE): ParsedNumber {
  const s = text
    .trim()
    .replace(/\u2212/g, '-')
    .replace(',', '.');
  if (s === '') return { ok: false, message: 'Enter a number.' };
  let value: number;
  const fraction = /^(-?\d+(?:\.\d+)?)\s*\/\s*(\d+(?:\.\d+)?)$/.exec(s);
  if (fraction) {
    const den = Number(fraction[2]);
    if (den === 0) return { ok: false, message: 'A fraction cannot have 0 below the line.' };
    value = Number(fraction[1]) / den;
  } else if (/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(s)) {
    value = Number(s);
  } else {
    return { ok: false, message: `“${s.slice(0, 20)}” is not a number.` };
  }
  if (!Number.isFinite(value)) return { ok: false, message: 'That number is too large.' };
  if (Math.abs(value) > max) {
    return { ok: true, value: Math.sign(value) * max, clamped: true };
  }
  return { ok: true, value: value === 0 ? 0 : value, clamped: false };
}

/** What typing `text` into a field does: the value to use (if any) and the words beside it. */
export interface FieldVerdict {
  /** The number to use; absent when the text is refused and the last good value stays. */
  readonly value?: number;
  /** Beside the field: why it was refused, or that it was clamped; empty when all is well. */
  readonly message: string;
  readonly invalid: boolean;
}

/**
 * The one refusal rule for every numeric field of the app: `label` names the field, `last`
 * is its last good value (kept on a refusal), `max` the magnitude it is clamped to.
 */
export function fieldVerdict(
  text: string,
  label: string,
  last: number,
  max = MAX_MAGNITUDE,
  format: (x: number) => string = String,
): FieldVerdict {
  const parsed = parseNumber(text, max);
  if (!parsed.ok) {
    return { message: `${label}: ${parsed.message} Keeping ${format(last)}.`, invalid: true };
  }
  return {
    value: parsed.value,
    message: parsed.clamped
      ? `${label}: numbers are kept within ±${max.toLocaleString('en')}; using ${format(parsed.value)}.`
      : '',
    invalid: false,
  };
}
