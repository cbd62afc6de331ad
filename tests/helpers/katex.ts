import katex from 'katex';
import { KATEX_OPTIONS } from '../../src/ui/formula';

/** KaTeX's HTML for a display formula as the app typesets it, except that a TeX error throws instead of showing. */
export function typeset(tex: string): string {
  return katex.renderToString(tex, { ...KATEX_OPTIONS, throwOnError: true, displayMode: true, output: 'html' });
}
