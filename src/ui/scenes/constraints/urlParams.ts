/**
 * The constraints scene's URL: `c=v0,v1,d0,d1` (one token per slot, see constraintSet),
 * `g=x1,y1;…;x4,y4` (G in the slots' order) and `step=k` (the Gauss-Jordan step shown).
 * Parsing never throws: a malformed part keeps its default with a polite message. Pure.
 */
import type { Parsed } from '../../kit/urlState';
import { parseCurveParams, quote } from '../../kit/urlState';
import { HERMITE_SLOTS, parseSlotsParam } from './constraintSet';
import type { ConstraintsState } from './state';
import { defaultState, derive, withGeometry, withSlots } from './state';

export function parseConstraintsParams(params: URLSearchParams): Parsed<ConstraintsState> {
  const messages: string[] = [];
  let slots = HERMITE_SLOTS;
  const raw = params.get('c');
  if (raw !== null) {
    const parsed = parseSlotsParam(raw);
    if (parsed.ok) slots = parsed.slots;
    else
      messages.push(
        `The constraints c=${quote(raw)} were ignored: ${parsed.why} Showing the Hermite set Q(0), Q(1), Q'(0), Q'(1) instead.`,
      );
  }
  let state = withSlots(defaultState(), slots);
  const gRaw = params.get('g');
  if (gRaw !== null) {
    const parsed = parseCurveParams(new URLSearchParams({ g: gRaw }));
    if (parsed.value.geometry) state = withGeometry(state, parsed.value.geometry);
    else messages.push(...parsed.messages);
  }
  const stepRaw = params.get('step');
  if (stepRaw !== null) {
    const total = derive(state).result.steps.length;
    const step = /^\d+$/.test(stepRaw.trim()) ? Number(stepRaw) : NaN;
    if (Number.isInteger(step) && step >= 0 && step <= total) state = { ...state, step };
    else
      messages.push(`step=${quote(stepRaw)} was ignored: this inversion has steps 0 to ${total}.`);
  }
  return { value: state, messages };
}
