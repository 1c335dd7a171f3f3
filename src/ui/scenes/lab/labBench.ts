/**
 * The lab's workbench, in the plane or in space, swapped as the state's `dim` changes. The 3D
 * workbench (its 3D view, the largest part of the lab) is a chunk of its own, fetched only
 * when the lab is first shown in space, so the lab opening in 2D never asks for it. Until it is
 * in, the 2D workbench stays, whole; if it cannot be fetched (offline, no cache), the scene
 * says so politely and stays in the plane.
 */
import { appendChildren } from '../../kit/dom';
import { createCurveWorkbench } from '../../parts/curveWorkbench';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import type { LabDimension, LabState } from './labState';
import type { LabWorkbench } from './spaceWorkbench';

type SpaceModule = typeof import('./spaceWorkbench');

/** The 3D workbench's module: fetched once, kept; a failed fetch is tried again next time. */
let spaceModule: Promise<SpaceModule> | undefined;

export function loadSpaceWorkbench(): Promise<SpaceModule> {
  spaceModule ??= import('./spaceWorkbench').catch((error: unknown) => {
    spaceModule = undefined;
    throw error;
  });
  return spaceModule;
}

export const SPACE_FAILED =
  'The 3D view could not be loaded (is the network down?), so the lab stays in 2D. Try 3D again once you are back online.';

export interface LabBenchOptions {
  readonly store: Store<LabState>;
  readonly theme: FigureTheme;
  /** Where the workbench goes (the scene frame's body). */
  readonly host: HTMLElement;
  /** Whether the blending plot compares the families (the toolbar's checkbox). */
  compare(): boolean;
  /** A workbench is shown: the toolbar follows its dimension. */
  shown(dim: LabDimension): void;
  /** The 3D workbench is on its way (true) or has come or failed (false). */
  busy(on: boolean): void;
  notify(messages: readonly string[]): void;
}

export interface LabBench {
  /** The dimension of the workbench shown (undefined until the first is in). */
  dim(): LabDimension | undefined;
  /**
   * Shows the workbench for `dim`; a promise while the 3D one is fetched (resolved once it is
   * shown, or the plane kept), undefined when done at once.
   */
  show(dim: LabDimension): Promise<void> | undefined;
  setCompare(on: boolean): void;
  fit(): void;
  destroy(): void;
}

export function createLabBench(options: LabBenchOptions): LabBench {
  const { store, theme, host } = options;
  let bench: LabWorkbench | undefined;
  let benchDim: LabDimension | undefined;
  let live = true;
  let loading: Promise<void> | undefined;

  const place = (next: LabWorkbench, dim: LabDimension): void => {
    next.setCompare(options.compare());
    if (bench) bench.element.replaceWith(next.element);
    else appendChildren(host, next.element);
    bench?.destroy();
    bench = next;
    benchDim = dim;
    options.shown(dim);
  };
  const arrived = (space: SpaceModule): void => {
    // The student may have gone back to 2D meanwhile, or left the scene.
    if (live && store.get().dim === 3) place(space.createSpaceWorkbench(store, theme), 3);
  };
  const failed = (): void => {
    if (!live) return;
    options.notify([SPACE_FAILED]);
    // The dimension is not an undo step (LAB_HISTORY): going back to 2D leaves history as it was.
    store.set((s) => (s.dim === 3 ? { ...s, dim: 2 } : s));
    if (!bench) place(planeWorkbench(store, theme), 2);
  };
  const showSpace = (): Promise<void> => {
    if (loading) return loading;
    options.busy(true);
    loading = loadSpaceWorkbench()
      .then(arrived, failed)
      .finally(() => {
        loading = undefined;
        if (live) options.busy(false);
      });
    return loading;
  };
  return {
    dim: () => benchDim,
    show(dim) {
      if (dim === benchDim) return undefined;
      if (dim === 3) return showSpace();
      place(planeWorkbench(store, theme), 2);
      return undefined;
    },
    setCompare: (on) => bench?.setCompare(on),
    fit: () => bench?.fit(),
    destroy() {
      live = false;
      bench?.destroy();
    },
  };
}

/** The plane's workbench, as the lab uses either. */
function planeWorkbench(store: Store<LabState>, theme: FigureTheme): LabWorkbench {
  const plane = createCurveWorkbench(store, theme);
  return {
    element: plane.element,
    setCompare: (on) => plane.setCompare(on),
    fit: () => plane.curve.fit(),
    destroy: () => plane.destroy(),
  };
}
