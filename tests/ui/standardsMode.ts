/**
 * Imported first by tests that typeset in happy-dom: KaTeX checks the document's mode once, as
 * it loads, and refuses quirks mode; happy-dom's document does not say it is in standards mode.
 */
Object.defineProperty(document, 'compatMode', { value: 'CSS1Compat' });
