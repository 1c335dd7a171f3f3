// `npm test`: every check, arranged for CI's two cores.
//
// The browser suite is the long pole (build, then about eight minutes of Playwright), and it
// leaves about a third of the CPU idle while its tests wait on frames, timers and the server.
// The static checks and the unit tests (about three CPU-minutes) run beside it at the lowest
// priority (`nice -n 19`), so they take that idle time rather than the suite's: one after the
// other they added two minutes to CI. Each background check's output is printed in one block
// when it ends; the suite's streams as it runs. The exit code is 1 if any check failed.
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';

/** The package scripts that run beside the browser suite; the first three side by side. */
const STATIC_CHECKS = ['format:check', 'lint', 'typecheck'];
const UNIT = 'test:unit';
/** Build, then the browser suite, in the foreground at normal priority. */
const SUITE = ['build', 'test:e2e'];

/** Whether `nice` is there to lower a check's priority (not on Windows). */
const canNice = process.platform !== 'win32';

/**
 * Runs `npm run <script>` and resolves with its outcome. In the background its output is kept
 * and printed in one block at the end, so it never interleaves with the suite's lines.
 */
function runScript(script, { background }) {
  const started = Date.now();
  const args = ['run', '--silent', script];
  const [command, argv] =
    background && canNice ? ['nice', ['-n', '19', npm, ...args]] : [npm, args];
  return new Promise((resolve) => {
    const child = spawn(command, argv, {
      cwd: root,
      stdio: background ? ['ignore', 'pipe', 'pipe'] : 'inherit',
      env: process.env,
    });
    const output = [];
    child.stdout?.on('data', (chunk) => output.push(chunk));
    child.stderr?.on('data', (chunk) => output.push(chunk));
    const finish = (code) => {
      const result = { script, ok: code === 0, seconds: (Date.now() - started) / 1000 };
      if (background) printBlock(result, Buffer.concat(output).toString());
      resolve(result);
    };
    child.on('error', (error) => {
      output.push(Buffer.from(`${error.message}\n`));
      finish(1);
    });
    child.on('close', finish);
  });
}

/** One background check's output, framed by its name, outcome and time. */
function printBlock({ script, ok, seconds }, text) {
  const head = `── ${script}: ${ok ? 'passed' : 'FAILED'} in ${seconds.toFixed(0)} s `;
  const body = text.trimEnd();
  process.stdout.write(`\n${head.padEnd(72, '─')}\n${body ? `${body}\n` : ''}${'─'.repeat(72)}\n`);
}

/** Runs scripts one after another, stopping at the first that fails. */
async function inSequence(scripts, options) {
  const results = [];
  for (const script of scripts) {
    const result = await runScript(script, options);
    results.push(result);
    if (!result.ok) break;
  }
  return results;
}

const background = (async () => {
  const checks = await Promise.all(
    STATIC_CHECKS.map((script) => runScript(script, { background: true })),
  );
  return [...checks, await runScript(UNIT, { background: true })];
})();
const suite = await inSequence(SUITE, { background: false });
const results = [...(await background), ...suite];

const skipped = [...STATIC_CHECKS, UNIT, ...SUITE].filter(
  (script) => !results.some((r) => r.script === script),
);
process.stdout.write('\nnpm test:\n');
for (const { script, ok, seconds } of results) {
  process.stdout.write(`  ${ok ? 'passed' : 'FAILED'}  ${script} (${seconds.toFixed(0)} s)\n`);
}
for (const script of skipped)
  process.stdout.write(`  skipped ${script} (a step before it failed)\n`);
process.exit(results.every((r) => r.ok) && skipped.length === 0 ? 0 : 1);
