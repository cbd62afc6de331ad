/** English text. Every key here must also be in ko.ts (type-checked, and a unit test). */
import { shellEn } from './shell.en';
import { chaptersEn } from './chapters.en';
import { eulerEn } from './euler.en';
import { slerpEn } from './slerp.en';
import { gimbalEn } from './gimbal.en';
import { matrixEn } from './matrix.en';

export const en = { ...shellEn, ...chaptersEn, ...eulerEn, ...slerpEn, ...matrixEn, ...gimbalEn } as const;
export type I18nKey = keyof typeof en;
