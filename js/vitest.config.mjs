// The unit and property tests (test/*.test.ts); the browser test is test/browser.mjs.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: { include: ['test/**/*.test.ts'], testTimeout: 60000 },
});
