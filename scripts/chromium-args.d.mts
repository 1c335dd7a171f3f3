/** The switches for the browser at `executablePath` (see chromium-args.mjs). */
export declare function chromiumArgs(executablePath: string): string[];
