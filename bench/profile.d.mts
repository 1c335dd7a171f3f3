export interface CallFrame {
  functionName: string;
  url: string;
  lineNumber: number;
  columnNumber: number;
}
export interface Profile {
  nodes: { id: number; callFrame: CallFrame; children?: number[] }[];
  samples: number[];
  timeDeltas: number[];
}
export declare function sourceLookup(map: {
  mappings: string;
  sources: string[];
}): (line: number, column: number) => { source: string; line: number } | undefined;
export declare function flushProfile(
  profile: Profile,
  sourceOf: (frame: CallFrame, withLine?: boolean) => string,
  isFlush: (frame: CallFrame, caller: CallFrame | undefined) => boolean,
): {
  totalMs: number;
  flushMs: number;
  parts: [string, number][];
  files: [string, number][];
  self: [string, number][];
};
