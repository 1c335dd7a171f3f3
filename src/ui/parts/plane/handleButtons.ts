/**
 * The focusable buttons over a plane's handles: one per handle, named for a screen reader and
 * moved onto its point, so the keyboard and the pointer reach every handle. A render writes
 * only what changed; a button whose handle object and camera are the ones it was last given
 * needs nothing at all (a spline of 1000 ducks moves one).
 */
import type { Vec2 } from '../../../math';
import type { Camera } from '../../../render/camera';
import { worldToScreen } from '../../../render/camera';
import { appendChildren, h } from '../../kit/dom';
import type { PlaneHandle } from './types';
import { handleName } from './words';

export interface HandleButtons {
  /** Makes one button per handle and brings each up to date with its handle and `cam`. */
  sync(handles: readonly PlaneHandle[], cam: Camera | undefined): void;
}

/** Where a handle's button goes: onto its point, or far off the page when it has none. */
export function buttonTransform(cam: Camera, position: Vec2): string {
  const [x, y] = worldToScreen(cam, position[0], position[1]);
  const ok = Number.isFinite(x) && Number.isFinite(y);
  return `translate(${ok ? x : -9999}px, ${ok ? y : -9999}px)`;
}

/** What a button was last given. */
interface Shown {
  color: string;
  transform: string;
  label: string;
  name: string;
  handle?: PlaneHandle;
  cam?: Camera;
}

/**
 * The buttons in `layer`; `attach` gives each new one its gestures, with a way to learn which
 * handle it stands for now.
 */
export function createHandleButtons(
  layer: HTMLElement,
  attach: (button: HTMLButtonElement, index: () => number) => void,
): HandleButtons {
  const buttons: HTMLButtonElement[] = [];
  const shown: Shown[] = [];

  function add(): void {
    const b = h('button', {
      type: 'button',
      class: 'handle',
      'aria-roledescription': 'movable point',
    });
    attach(b, () => buttons.indexOf(b));
    appendChildren(layer, b);
    buttons.push(b);
    shown.push({ color: '', transform: '', label: '', name: '' });
  }

  function update(b: HTMLButtonElement, was: Shown, hd: PlaneHandle, cam?: Camera): void {
    if (was.handle === hd && was.cam === cam) return;
    was.handle = hd;
    was.cam = cam;
    if (was.label !== hd.label) b.dataset.handle = was.label = hd.label;
    if (was.color !== hd.color) b.style.setProperty('--handle-color', (was.color = hd.color));
    const name = handleName(hd);
    if (was.name !== name) b.setAttribute('aria-label', (was.name = name));
    if (!cam) return;
    const transform = buttonTransform(cam, hd.position);
    if (was.transform !== transform) b.style.transform = was.transform = transform;
  }

  return {
    sync(handles, cam) {
      while (buttons.length > handles.length) {
        buttons.pop()?.remove();
        shown.pop();
      }
      while (buttons.length < handles.length) add();
      handles.forEach((hd, i) => update(buttons[i]!, shown[i]!, hd, cam));
    },
  };
}
