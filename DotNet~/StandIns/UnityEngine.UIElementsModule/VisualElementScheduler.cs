// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/VisualElementScheduler.cs (VisualElement.schedule,
// IVisualElementScheduler.Execute(Action), IVisualElementScheduledItem: element, isActive, Every, StartingIn, Pause,
// Resume).
// Written for the .NET stand-in: nothing runs by itself (there is no panel or editor loop); items are kept and can be
// run by a test through the internal RunScheduled. Execute(Action<TimerState>) is left out.
using System;
using System.Collections.Generic;

namespace UnityEngine.UIElements
{
    /// <summary>A scheduled callback of an element.</summary>
    public interface IVisualElementScheduledItem
    {
        VisualElement element { get; }
        bool isActive { get; }
        void Resume();
        void Pause();
        IVisualElementScheduledItem StartingIn(long delayMs);
        IVisualElementScheduledItem Every(long intervalMs);
    }

    /// <summary>Schedules callbacks on an element.</summary>
    public interface IVisualElementScheduler
    {
        IVisualElementScheduledItem Execute(Action updateEvent);
    }

    public partial class VisualElement : IVisualElementScheduler
    {
        readonly List<ScheduledItem> m_Scheduled = new List<ScheduledItem>();

        public IVisualElementScheduler schedule => this;

        IVisualElementScheduledItem IVisualElementScheduler.Execute(Action updateEvent)
        {
            var item = new ScheduledItem(this, updateEvent);
            m_Scheduled.Add(item);
            return item;
        }

        /// <summary>Runs every active scheduled callback once (stand-in helper for tests).</summary>
        internal void RunScheduled()
        {
            foreach (ScheduledItem item in m_Scheduled.ToArray())
                if (item.isActive)
                    item.Run();
        }

        sealed class ScheduledItem : IVisualElementScheduledItem
        {
            readonly Action m_Action;
            long m_Interval;

            public ScheduledItem(VisualElement element, Action action)
            {
                this.element = element;
                m_Action = action;
                isActive = true;
            }

            public VisualElement element { get; }
            public bool isActive { get; private set; }
            public void Resume() => isActive = true;
            public void Pause() => isActive = false;
            public IVisualElementScheduledItem StartingIn(long delayMs) => this;

            public IVisualElementScheduledItem Every(long intervalMs)
            {
                m_Interval = intervalMs;
                return this;
            }

            public void Run()
            {
                m_Action?.Invoke();
                if (m_Interval <= 0)
                    isActive = false;
            }
        }
    }
}
