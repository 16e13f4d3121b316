using System;

namespace SailingPlus.ARWater
{
    // EnvironmentDepth's fixed (owner, camera, level) slots over plain references, so it runs headless; dead owners'
    // are reused.
    internal sealed class EnvironmentDepthSlots<TOwner, TCamera> where TOwner : class where TCamera : class
    {
        readonly TOwner[] _owners;
        readonly TCamera[] _cameras;
        readonly EnvironmentDepthLevel[] _levels;
        readonly Func<TOwner, bool> _isAlive;

        public EnvironmentDepthSlots(int count, Func<TOwner, bool> isAlive)
        {
            if (count < 1) throw new ArgumentOutOfRangeException(nameof(count), count, "at least one slot");
            _owners = new TOwner[count];
            _cameras = new TCamera[count];
            _levels = new EnvironmentDepthLevel[count];
            _isAlive = isAlive ?? throw new ArgumentNullException(nameof(isAlive));
        }

        public int count => _owners.Length;

        bool Taken(int i) => _owners[i] != null && _isAlive(_owners[i]);

        public EnvironmentDepthLevel For(TCamera camera)
        {
            if (camera == null) return EnvironmentDepthLevel.None;
            for (int i = 0; i < _owners.Length; i++)
                if (ReferenceEquals(_cameras[i], camera) && Taken(i)) return _levels[i];
            return EnvironmentDepthLevel.None;
        }

        public bool Publish(TOwner owner, TCamera camera, EnvironmentDepthLevel level)
        {
            if (owner == null || camera == null || !_isAlive(owner)) return false;
            int free = -1;
            for (int i = 0; i < _owners.Length; i++)
            {
                if (ReferenceEquals(_owners[i], owner))
                {
                    _cameras[i] = camera;
                    _levels[i] = level;
                    return true;
                }
                if (free < 0 && !Taken(i)) free = i;
            }
            if (free < 0) return false;
            _owners[free] = owner;
            _cameras[free] = camera;
            _levels[free] = level;
            return true;
        }

        public void Withdraw(TOwner owner)
        {
            if (owner == null) return;
            for (int i = 0; i < _owners.Length; i++)
            {
                if (!ReferenceEquals(_owners[i], owner)) continue;
                _owners[i] = null;
                _cameras[i] = null;
                _levels[i] = EnvironmentDepthLevel.None;
            }
        }
    }
}
