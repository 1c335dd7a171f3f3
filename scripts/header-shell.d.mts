/** The scene whose header the shell copies. */
export declare const SHELL_SCENE: string;

/** The shell's HTML, from the app's header element. */
export declare function headerShell(header: Element | null): string;

/** index.html with the shell in its (empty) app element. */
export declare function withHeaderShell(page: string, header: string): string;
