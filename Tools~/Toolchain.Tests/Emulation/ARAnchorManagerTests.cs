using System;
using NUnit.Framework;
using Unity.XR.CoreUtils;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Tools.Tests.Emulation
{
    // ARAnchorManager over ARCore's anchors on the simulated phone (AR Foundation 6.0.8): anchors attached to a plane.
    public class ARAnchorManagerTests
    {
        [SetUp]
        public void SetUp() => Engine.isPlaying = true;

        [TearDown]
        public void TearDown() => Engine.Reset();

        static (ARAnchorManager anchors, ARPlane plane) Rig()
        {
            ARSimulation.AddTable();
            XROrigin origin = ARRig.TrackingScene(out _);
            var planes = origin.gameObject.AddComponent<ARPlaneManager>();
            var anchors = origin.gameObject.AddComponent<ARAnchorManager>();
            ARRig.FramesUntil(() => planes.trackables.count == 1);
            foreach (ARPlane plane in planes.trackables) return (anchors, plane);
            return (anchors, null);
        }

        [Test]
        public void AnAnchorAttachedToAPlaneIsCreatedAtOnceAtThePoseAndFollowsThePlane()
        {
            (ARAnchorManager anchors, ARPlane plane) = Rig();
            var pose = new Pose(plane.transform.position + new Vector3(0.2f, 0f, 0.1f), plane.transform.rotation);
            ARAnchor anchor = anchors.AttachAnchor(plane, pose);
            Assert.That(anchor, Is.Not.Null);
            Assert.That(anchor.name, Does.StartWith("Anchor "));
            Assert.That(anchor.transform.parent, Is.EqualTo(anchors.GetComponent<XROrigin>().TrackablesParent));
            Assert.That(Vector3.Distance(anchor.transform.position, pose.position), Is.LessThan(1e-5f));
            Assert.That(anchors.trackables.count, Is.EqualTo(1));

            SimulatedSurface table = ARSimulation.surfaces[0];
            table.pose = new Pose(table.pose.position + new Vector3(0f, 0.02f, 0f), table.pose.rotation);
            ARRig.Frames(1);
            Assert.That(Vector3.Distance(anchor.transform.position, pose.position + new Vector3(0f, 0.02f, 0f)), Is.LessThan(1e-5f));
        }

        [Test]
        public void ARemovedAnchorIsDestroyedAtOnceWhilePendingElseAtTheNextUpdate()
        {
            (ARAnchorManager anchors, ARPlane plane) = Rig();
            var pose = new Pose(plane.transform.position, plane.transform.rotation);
            ARAnchor pending = anchors.AttachAnchor(plane, pose);
            Assert.That(anchors.TryRemoveAnchor(pending), Is.True);
            Assert.That(anchors.trackables.count, Is.Zero, "pending: forgotten at once");
            Assert.That(anchors.TryRemoveAnchor(anchors.AttachAnchor(plane, pose)), Is.True);

            ARAnchor reported = anchors.AttachAnchor(plane, pose);
            ARRig.Frames(1);
            Assert.That(anchors.TryRemoveAnchor(reported), Is.True);
            Assert.That(anchors.trackables.count, Is.EqualTo(1), "reported: until the provider says it is gone");
            ARRig.Frames(1);
            Assert.That(anchors.trackables.count, Is.Zero);
            Assert.That(reported == null, Is.True, "destroyed");
            Assert.That(ARSimulation.anchors, Is.Empty);
        }

        [Test]
        public void ADisabledManagerOrNoPlaneIsRefusedAsARFoundationDoes()
        {
            (ARAnchorManager anchors, ARPlane plane) = Rig();
            Assert.Throws<ArgumentNullException>(() => anchors.AttachAnchor(null, default));
            anchors.enabled = false;
            var e = Assert.Throws<InvalidOperationException>(() => anchors.AttachAnchor(plane, default));
            Assert.That(e.Message, Is.EqualTo("Cannot create an anchor from a disabled anchor manager."));
        }
    }
}
