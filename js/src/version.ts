// The package version; must equal include/threepoint/version.hpp (checked by test/version.test.ts).
export const version = '0.1.0';
