/** All English text, every room's, as one key set: the I18nKey type, and what the unit test compares with ko.ts. At run time each chapter's part is loaded with the chapter (registry.ts). */
import { shellEn } from './shell.en';
import { chaptersEn } from './chapters.en';
import { eulerEn } from './euler.en';
import { slerpEn } from './slerp.en';
import { gimbalEn } from './gimbal.en';
import { matrixEn } from './matrix.en';

export const en = { ...shellEn, ...chaptersEn, ...eulerEn, ...slerpEn, ...matrixEn, ...gimbalEn } as const;
export type I18nKey = keyof typeof en;
