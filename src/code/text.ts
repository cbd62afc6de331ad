/**
 * A snippet as lines of code and comments. Code is the same in every
 * language; a comment is a text key — the shell's (`code.*`) for what several
 * chapters say, a chapter's own (`<id>.code.*`, in its folder) for the rest —
 * so that a Korean page shows, and copies, Korean comments. `renderCode` writes the plain text
 * the code lens shows and copies.
 */
import type { ShellKey, Translate } from '../i18n';

/** Keys for comments in snippets: the shell's shared ones, and a chapter's own `<id>.code.*`. */
export type CodeKey = Extract<ShellKey, `code.${string}`> | `${string}.code.${string}`;

/** A whole-line comment: `// ` and its text in the page's language. */
export interface CodeComment {
  readonly comment: CodeKey;
  readonly vars?: Readonly<Record<string, string | number>>;
}

/** One line: code as it is, or a comment. */
export type CodeLine = string | CodeComment;
export type CodeText = readonly CodeLine[];

/** A comment line (both engines write `//`). */
export const comment = (key: CodeKey, vars?: CodeComment['vars']): CodeComment => ({ comment: key, vars });

/** The snippet as plain text: each comment translated and written as `// …`, lines joined with "\n". */
export function renderCode(text: CodeText, t: Translate<string>): string {
  return text.map((line) => (typeof line === 'string' ? line : `// ${t(line.comment, line.vars)}`)).join('\n');
}
