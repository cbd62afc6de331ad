/** 한국어 문구. 키는 en.ts와 같아야 합니다 (타입 검사와 단위 테스트가 확인). */
import type { I18nKey } from './en';
import { shellKo } from './shell.ko';
import { chaptersKo } from './chapters.ko';
import { eulerKo } from './euler.ko';
import { slerpKo } from './slerp.ko';
import { gimbalKo } from './gimbal.ko';
import { matrixKo } from './matrix.ko';

export const ko: Record<I18nKey, string> = { ...shellKo, ...chaptersKo, ...eulerKo, ...slerpKo, ...matrixKo, ...gimbalKo };
