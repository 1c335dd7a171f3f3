/**
 * The 3D view's own controls, in a row above its canvases: the projection, the draughtsman's
 * three views, what a drag does in the 3D view (across it, or up and down: the switch touch and
 * pen need, since they have no Shift), Fit view and Reset view.
 */
import type { Projection } from '../../render/camera3d';
import { h } from '../kit/dom';

export interface SpaceViewBarActions {
  projection(): Projection;
  setProjection(p: Projection): void;
  threeViews(): boolean;
  setThreeViews(on: boolean): void;
  fit(): void;
  reset(): void;
}

export interface SpaceViewBar {
  readonly element: HTMLElement;
  /** Whether a drag in the 3D view moves points up and down (z) rather than across the view. */
  heightMode(): boolean;
  /** Shows the view's state again (projection, three views). */
  sync(): void;
}

export function createSpaceViewBar(n: number, actions: SpaceViewBarActions): SpaceViewBar {
  const projectionId = `space-projection-${n}`;
  const projection = h(
    'select',
    { id: projectionId, class: 'select space-projection' },
    h('option', { value: 'perspective', text: 'Perspective' }),
    h('option', { value: 'orthographic', text: 'Orthographic' }),
  );
  projection.addEventListener('change', () =>
    actions.setProjection(projection.value === 'orthographic' ? 'orthographic' : 'perspective'),
  );
  const threeInput = h('input', { type: 'checkbox', class: 'space-three-views' });
  threeInput.addEventListener('change', () => actions.setThreeViews(threeInput.checked));
  let height = false;
  const heightButton = h('button', {
    type: 'button',
    class: 'chip space-height-mode',
    'aria-pressed': 'false',
    title: 'A drag in the 3D view moves a point up and down (z); Shift-drag does the same',
    text: 'Drag: height (z)',
  });
  heightButton.addEventListener('click', () => {
    height = !height;
    heightButton.setAttribute('aria-pressed', String(height));
  });
  const fitButton = h('button', {
    type: 'button',
    class: 'chip space-fit',
    title: 'Show the whole figure in every view',
    text: 'Fit view',
  });
  fitButton.addEventListener('click', () => actions.fit());
  const resetButton = h('button', {
    type: 'button',
    class: 'chip space-reset-view',
    title: 'Back to the standard view: from the front left, 30° above the ground',
    text: 'Reset view',
  });
  resetButton.addEventListener('click', () => actions.reset());
  const element = h(
    'div',
    { class: 'space-bar' },
    h(
      'span',
      { class: 'control' },
      h('label', { for: projectionId, class: 'control-label', text: 'Projection' }),
      projection,
    ),
    h('label', { class: 'check' }, threeInput, ' Top, front, side'),
    heightButton,
    fitButton,
    resetButton,
  );
  const sync = (): void => {
    if (projection.value !== actions.projection()) projection.value = actions.projection();
    threeInput.checked = actions.threeViews();
    // Paper has no bar: it says how the figure is seen, in words (print/sceneSheet.ts).
    element.dataset.paperWords = `${actions.projection() === 'orthographic' ? 'Orthographic' : 'Perspective'} view`;
  };
  sync();
  return { element, heightMode: () => height, sync };
}
