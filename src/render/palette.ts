/**
 * Colours and line styles shared by the picture, the plots and the matrices.
 * Okabe–Ito hues (safe for the common colour-vision deficiencies), each paired
 * with a dash pattern so colour is never the only cue.
 */

/**
 * One entry per row of the geometry vector G (and column of M): Okabe–Ito's
 * blue, vermillion, bluish green and reddish purple, darkened so that text in
 * them (matrix rows, labels) reads at 5:1 or more on white.
 */
export const GEOMETRY_COLORS = ['#0072B2', '#B84F00', '#007A5A', '#A8468A'] as const;

/** The same hues lightened for the dark scheme (7:1 or more on its background). */
export const DARK_GEOMETRY_COLORS = ['#56B4E9', '#FF9A5C', '#3FD4A6', '#E8A6D0'] as const;

/** Canvas dash patterns in CSS px, one per row of G: solid, dashed, dotted, dash-dot. */
export const GEOMETRY_DASHES: readonly (readonly number[])[] = [[], [9, 5], [2, 4], [10, 4, 2, 4]];

/** Names of the dash patterns, for legends read aloud. */
export const GEOMETRY_DASH_NAMES = ['solid', 'dashed', 'dotted', 'dash-dot'] as const;

export interface Theme {
  /** The dark scheme (for a figure's colours of its own: lighter kin of the same hues). */
  readonly dark: boolean;
  /** The colours of the rows of G, for this scheme. */
  readonly geometry: readonly string[];
  readonly background: string;
  readonly gridMinor: string;
  readonly gridMajor: string;
  readonly axis: string;
  readonly label: string;
  readonly curve: string;
  readonly polygon: string;
  readonly hull: string;
  readonly point: string;
  readonly velocity: string;
  readonly handleRing: string;
  /** Multiplies every stroke width and radius (projector mode thickens). */
  readonly strokeScale: number;
  /** Font size for canvas labels in CSS px. */
  readonly fontSize: number;
  readonly fontFamily: string;
}

const FONT = 'system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif';

export const LIGHT_THEME: Theme = {
  dark: false,
  geometry: GEOMETRY_COLORS,
  background: '#ffffff',
  gridMinor: '#eef0f3',
  gridMajor: '#dde1e7',
  axis: '#8a94a3',
  label: '#5b6472',
  curve: '#1c2330',
  polygon: '#9aa3b1',
  hull: 'rgba(0, 114, 178, 0.08)',
  point: '#1c2330',
  velocity: '#7a2e8e',
  handleRing: '#ffffff',
  strokeScale: 1,
  fontSize: 12,
  fontFamily: FONT,
};

export const DARK_THEME: Theme = {
  ...LIGHT_THEME,
  dark: true,
  geometry: DARK_GEOMETRY_COLORS,
  background: '#15191f',
  gridMinor: '#1f252d',
  gridMajor: '#2b323c',
  axis: '#6f7a89',
  label: '#a9b3c1',
  curve: '#f2f4f7',
  polygon: '#6f7a89',
  hull: 'rgba(86, 180, 233, 0.12)',
  point: '#f2f4f7',
  velocity: '#e0a3f0',
  handleRing: '#15191f',
};

/** Projector: thicker strokes, larger labels, stronger grid. */
export function projectorTheme(base: Theme): Theme {
  return {
    ...base,
    gridMinor: base === DARK_THEME ? '#262d36' : '#e4e7ec',
    gridMajor: base === DARK_THEME ? '#38414d' : '#c9ced6',
    axis: base === DARK_THEME ? '#9aa5b4' : '#5b6472',
    label: base === DARK_THEME ? '#d5dbe3' : '#2f3744',
    strokeScale: 1.8,
    fontSize: 17,
  };
}
