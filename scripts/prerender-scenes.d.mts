/**
 * The prerendered page of every scene (id → the HTML of the app's element) and the header
 * shell of index.html.
 */
export declare function prerenderScenes(
  root: string,
): Promise<{ pages: Record<string, string>; header: string }>;
