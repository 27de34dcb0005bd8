// The two pieces and the result of one cut made by a test; disposing it frees both pieces.
using System;
using RealtimeDestruction.Core;
using Unity.Collections;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    internal sealed class CutOutcome : IDisposable
    {
        public MeshBuffers Positive;
        public MeshBuffers Negative;
        public CutResult Result;

        public static CutOutcome Run(in MeshBuffers input, CutPlane plane, CutOptions options)
        {
            var scratch = new CutScratch(Allocator.Persistent);
            try
            {
                return Run(input, plane, options, ref scratch);
            }
            finally
            {
                scratch.Dispose();
            }
        }

        public static CutOutcome Run(in MeshBuffers input, CutPlane plane, CutOptions options, ref CutScratch scratch)
        {
            var outcome = new CutOutcome
            {
                Positive = new MeshBuffers(input.Layout, 16, 16, 2, Allocator.Persistent),
                Negative = new MeshBuffers(input.Layout, 16, 16, 2, Allocator.Persistent),
            };
            outcome.Result = PlaneCut.Cut(input, plane, options, ref outcome.Positive, ref outcome.Negative, ref scratch);
            return outcome;
        }

        public void Dispose()
        {
            Positive.Dispose();
            Negative.Dispose();
        }
    }
}
