// The numbered examples print the same numbers as the C++ ones (examples/js/expected/*.txt is the
// C++ output). They import the built package (dist/), so `npm test` builds first.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const dir = new URL('../../examples/js/', import.meta.url);
const built = existsSync(fileURLToPath(new URL('../dist/index.js', import.meta.url)));

describe.skipIf(!built)('examples/js print what examples/cpp print', () => {
  for (const name of ['01_quickstart', '02_robot_retarget', '03_network_smoothing']) {
    it(name, () => {
      const got = execFileSync(process.execPath, [fileURLToPath(new URL(`${name}.mjs`, dir))], { encoding: 'utf8' });
      expect(got).toBe(readFileSync(new URL(`expected/${name}.txt`, dir), 'utf8'));
    });
  }
});
