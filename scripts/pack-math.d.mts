/** The project's folder. */
export declare const ROOT: string;

/** The README's example code under "The math core as a library". */
export declare function readmeExample(): string;

/** One file of `npm pack --json`'s record. */
export interface PackedFile {
  path: string;
  size: number;
}

/** The project packed and installed into an empty folder (see pack-math.mjs). */
export interface Installed {
  /** The temporary folder holding the tarball and the consumer project. */
  work: string;
  tarball: string;
  pack: { filename: string; size: number; unpackedSize: number; files: PackedFile[] };
  /** The empty project the tarball was installed into. */
  consumer: string;
  /** consumer/node_modules/curves-lab. */
  packageDir: string;
}

export declare function packAndInstall(): Installed;
