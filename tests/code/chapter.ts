/** A chapter's state, model and code sample for a URL query, as the runtime makes them. */
import { CHAPTERS } from '../../src/app/catalog';
import type { Chapter } from '../../src/app/chapter';
import { parseParams } from '../../src/app/params';
import { chapterParams, loadTexts } from '../../src/app/runtime';
import type { CodeSample } from '../../src/ui/codeLens';

const loaded = new Map<string, Chapter>();
export async function loadChapter(id: string): Promise<Chapter> {
  if (!loaded.has(id)) loaded.set(id, await CHAPTERS.find((entry) => entry.id === id)!.load());
  return loaded.get(id)!;
}

/** The chapter's texts in both languages (the app loads only the one it shows). */
export async function chapterTexts(
  id: string,
): Promise<{ readonly en: Readonly<Record<string, string>>; readonly ko: Readonly<Record<string, string>> }> {
  const chapter = await loadChapter(id);
  return { en: await loadTexts(chapter, 'en'), ko: await loadTexts(chapter, 'ko') };
}

export interface ChapterCode<S, M> {
  readonly state: S;
  readonly model: M;
  readonly sample: CodeSample;
}

/** What the chapter `id` shows for `query` (its URL parameters), and its code; `local` overrides local state. */
export async function chapterCode<S = Record<string, unknown>, M = unknown>(
  id: string,
  query: string,
  local: Record<string, unknown> = {},
): Promise<ChapterCode<S, M>> {
  const chapter = await loadChapter(id);
  const parsed = parseParams(chapterParams(chapter), new URLSearchParams(query));
  if (parsed.notices.length > 0) throw new Error(`${id}?${query}: ${JSON.stringify(parsed.notices)}`);
  let state = parsed.state as Record<string, unknown>;
  if (chapter.local) state = { ...state, ...chapter.local(state as never) };
  state = { ...state, ...local };
  const model = chapter.model(state as never);
  if (!chapter.code) throw new Error(`${id} declares no code`);
  return { state: state as S, model: model as M, sample: chapter.code(model, state as never) };
}
