// @vitest-environment happy-dom
/** The chapter contract's DOM part (contract.ts) for the chapters at even places in the registry. */
import { describeContract } from './contract';

describeContract(0);
