/**
 * A chapter's part of the URL for a state, as the shell writes it (src/app/shell.ts: serializeParams over the
 * chapter's parameters, defaults left out): what e2e's `hashParams` reads from the page, and the query a reload
 * reopens the chapter from.
 */
import { serializeParams } from '../../src/app/params';
import { chapterParams } from '../../src/app/runtime';
import { loadChapter } from '../code/chapter';

/** The URL's parameters for `state` (a `changes` entry of a mounted chapter). */
export async function urlParams(chapterId: string, state: Readonly<Record<string, unknown>>): Promise<URLSearchParams> {
  const chapter = await loadChapter(chapterId);
  return new URLSearchParams(serializeParams(chapterParams(chapter), state as never));
}
