using System;
using System.Collections.Generic;
using NUnit.Framework;

namespace SailingPlus.ARWater.Tests
{
    // EnvironmentDepth's per-camera registry, over plain references (EnvironmentDepthTests has it with real cameras in
    // Unity). "Destroyed" owners are those the liveness test says are gone, as Unity's null check does.
    public class EnvironmentDepthSlotsTests
    {
        readonly HashSet<object> _destroyed = new HashSet<object>();
        EnvironmentDepthSlots<object, object> _slots;
        readonly object _ownerA = new object(), _ownerB = new object(), _ownerC = new object();
        readonly object _cameraA = new object(), _cameraB = new object(), _cameraC = new object();

        [SetUp]
        public void SetUp()
        {
            _destroyed.Clear();
            _slots = new EnvironmentDepthSlots<object, object>(2, o => !_destroyed.Contains(o));
        }

        [Test]
        public void EachOwnerPublishesItsCameraReplacesItAndWithdrawsIt()
        {
            Assert.That(_slots.For(_cameraA), Is.EqualTo(EnvironmentDepthLevel.None), "nobody published it");
            Assert.That(_slots.Publish(_ownerA, _cameraA, EnvironmentDepthLevel.DepthTexture), Is.True);
            Assert.That(_slots.Publish(_ownerB, _cameraB, EnvironmentDepthLevel.DepthBuffer), Is.True);
            Assert.That(_slots.For(_cameraA), Is.EqualTo(EnvironmentDepthLevel.DepthTexture));
            Assert.That(_slots.For(_cameraB), Is.EqualTo(EnvironmentDepthLevel.DepthBuffer));

            Assert.That(_slots.Publish(_ownerA, _cameraA, EnvironmentDepthLevel.DepthBuffer), Is.True, "publishing again replaces the level");
            Assert.That(_slots.For(_cameraA), Is.EqualTo(EnvironmentDepthLevel.DepthBuffer));
            Assert.That(_slots.Publish(_ownerA, _cameraC, EnvironmentDepthLevel.DepthTexture), Is.True, "and the camera, in the same slot");
            Assert.That(_slots.For(_cameraA), Is.EqualTo(EnvironmentDepthLevel.None));
            Assert.That(_slots.For(_cameraC), Is.EqualTo(EnvironmentDepthLevel.DepthTexture));

            _slots.Withdraw(_ownerA);
            Assert.That(_slots.For(_cameraC), Is.EqualTo(EnvironmentDepthLevel.None));
            Assert.That(_slots.For(_cameraB), Is.EqualTo(EnvironmentDepthLevel.DepthBuffer), "another owner's camera is untouched");
            _slots.Withdraw(_ownerA);
            _slots.Withdraw(null);
            Assert.That(_slots.For(_cameraB), Is.EqualTo(EnvironmentDepthLevel.DepthBuffer), "withdrawing twice or nobody changes nothing");
        }

        [Test]
        public void WhenEverySlotIsTakenAnotherOwnerIsRefusedUntilOneFrees()
        {
            Assert.That(_slots.count, Is.EqualTo(2));
            _slots.Publish(_ownerA, _cameraA, EnvironmentDepthLevel.DepthTexture);
            _slots.Publish(_ownerB, _cameraB, EnvironmentDepthLevel.DepthTexture);
            Assert.That(_slots.Publish(_ownerC, _cameraC, EnvironmentDepthLevel.DepthTexture), Is.False);
            Assert.That(_slots.For(_cameraC), Is.EqualTo(EnvironmentDepthLevel.None), "a refused camera renders without depth");
            Assert.That(_slots.Publish(_ownerA, _cameraA, EnvironmentDepthLevel.DepthBuffer), Is.True, "an owner with a slot still updates it");

            _slots.Withdraw(_ownerB);
            Assert.That(_slots.Publish(_ownerC, _cameraC, EnvironmentDepthLevel.DepthTexture), Is.True);
            Assert.That(_slots.For(_cameraC), Is.EqualTo(EnvironmentDepthLevel.DepthTexture));
        }

        [Test]
        public void ADestroyedOwnerNoLongerCountsAndItsSlotIsReused()
        {
            _slots.Publish(_ownerA, _cameraA, EnvironmentDepthLevel.DepthTexture);
            _slots.Publish(_ownerB, _cameraB, EnvironmentDepthLevel.DepthTexture);
            _destroyed.Add(_ownerA);
            Assert.That(_slots.For(_cameraA), Is.EqualTo(EnvironmentDepthLevel.None), "destroyed without withdrawing");
            Assert.That(_slots.Publish(_ownerA, _cameraA, EnvironmentDepthLevel.DepthTexture), Is.False, "a destroyed owner cannot publish");
            Assert.That(_slots.Publish(_ownerC, _cameraC, EnvironmentDepthLevel.DepthBuffer), Is.True, "its slot is free again");
            Assert.That(_slots.For(_cameraC), Is.EqualTo(EnvironmentDepthLevel.DepthBuffer));
            Assert.That(_slots.For(_cameraA), Is.EqualTo(EnvironmentDepthLevel.None));
        }

        [Test]
        public void NullOwnersAndCamerasAreRefused()
        {
            Assert.That(_slots.Publish(null, _cameraA, EnvironmentDepthLevel.DepthTexture), Is.False);
            Assert.That(_slots.Publish(_ownerA, null, EnvironmentDepthLevel.DepthTexture), Is.False);
            Assert.That(_slots.For(null), Is.EqualTo(EnvironmentDepthLevel.None));
            Assert.That(_slots.Publish(_ownerA, _cameraA, EnvironmentDepthLevel.DepthTexture), Is.True, "nothing was taken by the refused calls");
            Assert.That(_slots.Publish(_ownerB, _cameraB, EnvironmentDepthLevel.DepthTexture), Is.True);
            Assert.That(() => new EnvironmentDepthSlots<object, object>(0, o => true), Throws.InstanceOf<ArgumentOutOfRangeException>());
            Assert.That(() => new EnvironmentDepthSlots<object, object>(1, null), Throws.InstanceOf<ArgumentNullException>());
        }

        [Test]
        public void PublishingAndReadingEveryFrameAllocatesNothing()
        {
            long bytes = Allocations.OfSecondRun(() =>
            {
                for (int i = 0; i < 100; i++)
                {
                    _slots.Publish(_ownerA, _cameraA, (EnvironmentDepthLevel)(i % 3));
                    _slots.For(_cameraA);
                    _slots.For(_cameraB);
                }
                _slots.Withdraw(_ownerA);
            });
            Assert.That(bytes, Is.Zero);
        }
    }
}
