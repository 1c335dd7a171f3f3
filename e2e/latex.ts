/**
 * Compiles a LaTeX snippet with Debian's pdflatex (texlive-latex-base; xcolor comes with
 * texlive-latex-recommended), inside the smallest document that has the packages it needs.
 * CI (.ci/run) installs both; where pdflatex is missing a test is skipped locally, with
 * the command that installs it, and fails under CI=true.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const INSTALL_LATEX =
  'apt-get install -y --no-install-recommends texlive-latex-base texlive-latex-recommended';

let available: boolean | undefined;
let warned = false;

/** True when `pdflatex` runs here. */
export function hasPdflatex(): boolean {
  available ??= spawnSync('pdflatex', ['--version'], { encoding: 'utf8' }).status === 0;
  return available;
}

/** Why a LaTeX test cannot run here, or undefined when it can (CI must: it throws there). */
export function latexMissing(): string | undefined {
  if (hasPdflatex()) return undefined;
  const message = `pdflatex is not installed; to compile the TeX exports: ${INSTALL_LATEX}`;
  if (process.env.CI) throw new Error(`CI must compile the TeX exports: ${message}`);
  // Said once per worker on the terminal too: a skip's reason is otherwise only in the report.
  if (!warned) console.warn(`skipped: ${message}`);
  warned = true;
  return message;
}

export interface LatexResult {
  readonly ok: boolean;
  /** The errors pdflatex wrote (lines starting with "!" and the context after them). */
  readonly errors: string;
}

/** `snippet` in `\documentclass{article}` with `packages`, compiled once, stopping at an error. */
export function compileLatex(snippet: string, packages: readonly string[]): LatexResult {
  const dir = mkdtempSync(join(tmpdir(), 'curves-lab-tex-'));
  try {
    const source = [
      '\\documentclass{article}',
      ...packages.map((p) => `\\usepackage{${p}}`),
      '\\begin{document}',
      snippet,
      '\\end{document}',
      '',
    ].join('\n');
    writeFileSync(join(dir, 'export.tex'), source);
    const run = spawnSync(
      'pdflatex',
      ['-interaction=nonstopmode', '-halt-on-error', '-no-shell-escape', 'export.tex'],
      { cwd: dir, encoding: 'utf8', timeout: 60_000 },
    );
    const log = readFileSync(join(dir, 'export.log'), 'utf8');
    const errors = log
      .split('\n')
      .flatMap((line, i, all) => (line.startsWith('!') ? all.slice(i, i + 4) : []))
      .join('\n');
    return { ok: run.status === 0 && errors === '', errors: errors || run.stdout.slice(-800) };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}
