/** The prerendered page of every scene: id → the HTML of the app's element. */
export declare function prerenderScenes(root: string): Promise<Record<string, string>>;
