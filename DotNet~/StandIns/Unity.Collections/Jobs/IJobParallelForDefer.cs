// Mirrors: needle-mirror/com.unity.collections 2.6.6 Unity.Collections/Jobs/IJobParallelForDefer.cs
// (IJobParallelForDefer, IJobParallelForDeferExtensions.Schedule(jobData, NativeList<U>, innerloopBatchCount,
// dependsOn)). As in Unity the iteration count is the list's Length read when the job starts, so a job scheduled
// before the list is filled (by a dependency) iterates over the filled list.
using System;
using System.Collections.Generic;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using UnityStandIns;

namespace Unity.Jobs
{
    /// <summary>A parallel-for job whose length comes from a NativeList when the job starts.</summary>
    public interface IJobParallelForDefer
    {
        void Execute(int index);
    }

    public static class IJobParallelForDeferExtensions
    {
        unsafe sealed class Work<T, U> : ParallelForJobWork where T : struct, IJobParallelForDefer where U : unmanaged
        {
            T m_Data;
            readonly NativeListData<U>* m_List;
            readonly AtomicSafetyHandle m_Safety;

            internal Work(T data, NativeList<U> list, int innerloopBatchCount)
                : base(innerloopBatchCount, false)
            {
                m_Data = data;
                Restrict(ref m_Data);
                m_List = list.m_ListData;
                m_Safety = list.m_Safety;
                // As in Unity, the job reads the list it takes its length from.
                if (AtomicSafetyHandle.IsHandleValid(list.m_Safety))
                {
                    Accesses ??= new List<HandleAccess>();
                    Accesses.Add(new HandleAccess
                    {
                        Node = list.m_Safety.versionNode, Reads = true, Writes = false,
                        Field = typeof(T).Name + " (the list of IJobParallelForDefer.Schedule)",
                        StaticSafetyId = list.m_Safety.staticSafetyId,
                    });
                }
            }

            protected override int GetLength()
            {
                // The list must still be alive when the job starts (Unity's job debugger checks the same).
                AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
                return m_List->m_length;
            }

            protected override void ExecuteRange(int begin, int end)
            {
                for (int i = begin; i < end; ++i)
                    m_Data.Execute(i);
            }
        }

        public static unsafe JobHandle Schedule<T, U>(this T jobData, NativeList<U> list, int innerloopBatchCount,
            JobHandle dependsOn = new JobHandle())
            where T : struct, IJobParallelForDefer
            where U : unmanaged
        {
            AtomicSafetyHandle.CheckExistsAndThrow(list.m_Safety);
            if (list.m_ListData == null)
                throw new InvalidOperationException("The NativeList passed to IJobParallelForDefer.Schedule has not been created.");
            return JobScheduler.Schedule(new Work<T, U>(jobData, list, innerloopBatchCount), dependsOn);
        }
    }
}
