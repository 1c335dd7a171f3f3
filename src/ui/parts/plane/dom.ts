/** A plane's elements: the canvas, the layer of handle buttons, "Fit view" and the words. */
import { h } from '../../kit/dom';

export interface PlaneDom {
  /** The stage: canvas, handle layer, fit button and description, in that order. */
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly handleLayer: HTMLElement;
  readonly fitButton: HTMLButtonElement;
  /** The live region, placed by the figure. */
  readonly live: HTMLElement;
  /** The text alternative, inside the stage. */
  readonly description: HTMLElement;
}

let planeCounter = 0;

export function createPlaneDom(label: string): PlaneDom {
  const canvas = h('canvas', { class: 'plane-canvas', 'aria-hidden': 'true' });
  const handleLayer = h('div', { class: 'handle-layer' });
  const live = h('div', { class: 'visually-hidden', 'aria-live': 'polite', role: 'status' });
  const descriptionId = `plane-description-${++planeCounter}`;
  // role=status: polite and atomic by definition (an explicit aria-live would make it
  // one more `[aria-live]` beside the move announcements).
  const description = h('p', {
    id: descriptionId,
    class: 'visually-hidden plane-description',
    role: 'status',
  });
  const fitButton = h('button', {
    class: 'chip fit-button',
    type: 'button',
    title: 'Show the whole figure',
    text: 'Fit view',
  });
  const element = h(
    'div',
    { class: 'plane', role: 'group', 'aria-label': label, 'aria-describedby': descriptionId },
    canvas,
    handleLayer,
    fitButton,
    description,
  );
  return { element, canvas, handleLayer, fitButton, live, description };
}
