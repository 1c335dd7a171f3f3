// The Chromium switches the e2e suite and the bench both launch with, in one place.
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  // Chromium 156 prewarms the omnibox popups as two WebUI renderers in every headless full
  // browser: a third of its CPU during the e2e suite, for a toolbar no page can see.
  '--disable-features=WebUIOmniboxPopup,WebUIOmniboxAimPopup,WebUIOmniboxFullPopup',
];
