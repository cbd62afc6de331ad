/**
 * What every Play gets beside its button: a speed (½×, 1×, 2×) and a step of one frame. The player keeps the
 * speed (it paces what plays by it); nothing else reads it.
 */
import type { Translate } from '../i18n';
import { el } from '../ui/dom';
import { createSegmented } from '../ui/segmented';
import { PLAY_SPEEDS, type ChapterPlayer, type PlaySpeed } from './player';

/** The speed and the frame step for `player`; `start` starts the chapter's animation (a frame step from nothing). */
export function createPlayTools(
  t: Translate<string>,
  id: string,
  player: ChapterPlayer,
  start: () => void,
): HTMLElement {
  const speed = createSegmented(
    t('play.speed'),
    PLAY_SPEEDS.map((value) => ({ value: String(value), label: value === 0.5 ? '½×' : `${value}×` })),
    '1',
    (value) => player.setSpeed(Number(value) as PlaySpeed),
    `${id}-speed`,
  );
  const frameButton = el('button', {
    type: 'button',
    className: 'button',
    'data-action': 'frame',
    text: t('play.frame'),
  });
  frameButton.addEventListener('click', () => player.frame(start));
  return el('div', { className: 'play-tools' }, speed.element, frameButton);
}
