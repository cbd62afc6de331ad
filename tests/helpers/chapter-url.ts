/**
 * A chapter's URL as the shell writes it from the state the chapter reports (src/app/shell.ts: serializeParams over
 * chapterParams): what a DOM test reads where a browser test reads the hash, and mounts again from where a browser
 * test reloads the page.
 */
import { serializeParams } from '../../src/app/params';
import { chapterParams } from '../../src/app/runtime';
import { loadChapter } from '../code/chapter';

/** The hash's chapter parameters for `state` (defaults left out, as the shell leaves them out). */
export async function urlParams(chapterId: string, state: Readonly<Record<string, unknown>>): Promise<URLSearchParams> {
  const chapter = await loadChapter(chapterId);
  return new URLSearchParams(serializeParams(chapterParams(chapter), state as never));
}

/** The query a reload of the page reads back for `state`: mount from it to check that a reload keeps it. */
export async function reloadQuery(chapterId: string, state: Readonly<Record<string, unknown>>): Promise<string> {
  return (await urlParams(chapterId, state)).toString();
}
