using System.Collections.Generic;
using Unity.XR.CoreUtils;
using UnityEngine.SubsystemsImplementation;
using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    // As AR Foundation 6.0.8's: the manager of one kind of trackable, on the XROrigin (origin, from Awake); each
    // Update while its subsystem runs takes the provider's changes (the derived manager's UpdateTrackables) into
    // the trackables, one GameObject each under the origin's TrackablesParent.
    public abstract class ARTrackableManager<TSubsystem, TSubsystemDescriptor, TProvider, TSessionRelativeData, TTrackable>
        : SubsystemLifecycleManager<TSubsystem, TSubsystemDescriptor, TProvider>, ITrackablesChanged<TTrackable>
        where TSubsystem : TrackingSubsystem<TSessionRelativeData, TSubsystem, TSubsystemDescriptor, TProvider>, new()
        where TSubsystemDescriptor : SubsystemDescriptorWithProvider<TSubsystem, TProvider>
        where TProvider : SubsystemProvider<TSubsystem>
        where TSessionRelativeData : struct, ITrackable
        where TTrackable : ARTrackable<TSessionRelativeData, TTrackable>
    {
        internal readonly Dictionary<ulong, TTrackable> m_TrackablesById = new Dictionary<ulong, TTrackable>();

        protected XROrigin origin { get; private set; }

        public TrackableCollection<TTrackable> trackables => new TrackableCollection<TTrackable>(m_TrackablesById);

        protected virtual void Awake()
        {
            origin = GetComponent<XROrigin>();
        }

        protected override void OnEnable()
        {
            base.OnEnable();
        }

        protected override void OnDisable()
        {
            base.OnDisable();
        }

        protected virtual void Update()
        {
            if (subsystem == null || !ARSimulation.IsRunning(subsystem))
                return;
            UpdateTrackables();
        }

        internal virtual void UpdateTrackables() { }

        internal TTrackable GetTrackable(ulong trackableId)
            => m_TrackablesById.TryGetValue(trackableId, out TTrackable trackable) ? trackable : null;
    }
}
