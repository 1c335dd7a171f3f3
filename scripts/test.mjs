// `npm test`: every check, arranged for CI's two cores.
//
// The browser suite is the long pole (build, then about eight minutes of Playwright), and it
// leaves about a third of the CPU idle while its tests wait on frames, timers and the server.
// The static checks and the unit tests (about three CPU-minutes) run beside it at the lowest
// priority, so they take that idle time rather than the suite's: one after the other they
// added two minutes to CI. Each background check's output is printed in one block when it
// ends; the suite's streams as it runs. The exit code is 1 if any check failed.
//
// The lowest priority takes two steps on Linux. With autogroups (the kernel's default), the
// CPU is shared fairly between sessions before nice counts, and Playwright starts each browser
// in a session of its own: a check at `nice 19` in our session still took a third of the CPU
// and made the suite 18 % slower. So each check gets a session of its own (detached), and that
// session's autogroup is set to nice 19 (/proc/<pid>/autogroup); `nice -n 19` covers kernels
// without autogroups.
import { spawn } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';

/** The package scripts that run beside the browser suite; the first three side by side. */
const STATIC_CHECKS = ['format:check', 'lint', 'typecheck'];
const UNIT = 'test:unit';
/**
 * At the lowest priority a unit test waits while the suite is busy: a 3 s property test took
 * 40 s beside it. Its time limit (vitest.config.ts) guards against a hang, not a slow machine,
 * so beside the suite it is CI's whole budget.
 */
const UNIT_ARGS = ['--testTimeout=600000'];
/** Build, then the browser suite, in the foreground at normal priority. */
const SUITE = ['build', 'test:e2e'];

/** Whether `nice` and sessions are there to lower a check's priority (not on Windows). */
const canNice = process.platform !== 'win32';
/** The background checks still running (their sessions are ended if `npm test` is stopped). */
const running = new Set();

/** Lowers the autogroup of the session `pid` leads to the lowest priority, where there is one. */
function lowerAutogroup(pid) {
  try {
    writeFileSync(`/proc/${pid}/autogroup`, '19');
  } catch {
    // No autogroups (or not Linux): `nice -n 19` alone is then the lowest priority.
  }
}

for (const signal of ['SIGINT', 'SIGTERM']) {
  process.on(signal, () => {
    for (const child of running) {
      try {
        process.kill(-child.pid, 'SIGTERM');
      } catch {
        // Already gone.
      }
    }
    process.exit(1);
  });
}

/**
 * Runs `npm run <script>` and resolves with its outcome. In the background its output is kept
 * and printed in one block at the end, so it never interleaves with the suite's lines.
 */
function runScript(script, { background, extra = [] }) {
  const started = Date.now();
  const args = ['run', '--silent', script, ...(extra.length ? ['--', ...extra] : [])];
  const [command, argv] =
    background && canNice ? ['nice', ['-n', '19', npm, ...args]] : [npm, args];
  return new Promise((resolve) => {
    const child = spawn(command, argv, {
      cwd: root,
      stdio: background ? ['ignore', 'pipe', 'pipe'] : 'inherit',
      env: process.env,
      detached: background && canNice,
    });
    if (background && canNice && child.pid !== undefined) {
      lowerAutogroup(child.pid);
      running.add(child);
    }
    const output = [];
    child.stdout?.on('data', (chunk) => output.push(chunk));
    child.stderr?.on('data', (chunk) => output.push(chunk));
    const finish = (code) => {
      running.delete(child);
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
  return [...checks, await runScript(UNIT, { background: true, extra: UNIT_ARGS })];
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
