// The Chromium switches the e2e suite and the bench launch with, in one place.
const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/**
 * Only for the full browser: Chromium 156 prewarms the omnibox popups as two WebUI renderers in
 * every headless full browser, a third of its CPU during the e2e suite, for a toolbar no page
 * can see. The headless shell has no browser UI, so it gets none of this. Chromium honours only
 * the last `--disable-features`, so this one replaces Playwright's own list (PaintHolding,
 * HttpsUpgrades, …): the shell, which the tests prefer, keeps Playwright's.
 */
const FULL_BROWSER_ARGS = [
  '--disable-features=WebUIOmniboxPopup,WebUIOmniboxAimPopup,WebUIOmniboxFullPopup',
];

/** The switches for the browser at `executablePath`. */
export function chromiumArgs(executablePath) {
  return /headless-shell/.test(executablePath)
    ? [...CHROMIUM_ARGS]
    : [...CHROMIUM_ARGS, ...FULL_BROWSER_ARGS];
}
