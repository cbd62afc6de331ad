// ESLint (flat config): typescript-eslint's recommended type-aware rules (recommendedTypeChecked, with the
// TypeScript project's types; plain JavaScript files without them), formatting left to Prettier.
import js from '@eslint/js';
import prettier from 'eslint-config-prettier';
import globals from 'globals';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  { ignores: ['dist/', 'dist-*/', 'node_modules/', 'test-results/', 'playwright-report/', 'screenshots/'] },
  js.configs.recommended,
  ...tseslint.configs.recommendedTypeChecked,
  {
    languageOptions: {
      globals: { ...globals.browser, ...globals.node },
      parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname },
    },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      // Nothing a user types or puts in a URL is ever parsed as HTML: text goes in through textContent.
      'no-restricted-properties': [
        'error',
        { property: 'innerHTML', message: 'Set text with textContent (or el()); never parse strings as HTML.' },
        { property: 'outerHTML', message: 'Set text with textContent (or el()); never parse strings as HTML.' },
        { property: 'insertAdjacentHTML', message: 'Build elements with el(); never parse strings as HTML.' },
      ],
    },
  },
  // Plain JavaScript (configs, the browser probes, the pretest script) is outside the TypeScript project.
  { files: ['**/*.js', '**/*.mjs'], ...tseslint.configs.disableTypeChecked },
  {
    files: ['src/**/*.ts'],
    rules: {
      'no-restricted-syntax': [
        'error',
        {
          selector: "CallExpression[callee.property.name='renderToString']",
          message: 'Use katex.render (renderTex): its styles go through the CSSOM, and no markup string is inserted.',
        },
      ],
    },
  },
  prettier,
);
