using NUnit.Framework;
using UnityEngine;

namespace SailingPlus.ARWater.Tests
{
    // EnvironmentDepthImage's globals with engine objects: what the water's _DEPTH variant reads (ShaderIDs), published
    // by one owner, withdrawn to nothing, and no longer counted once the owner is destroyed.
    public class EnvironmentDepthImageTests
    {
        GameObject _owner, _other;
        Texture2D _image;

        [SetUp]
        public void SetUp()
        {
            _owner = new GameObject("depth image owner");
            _other = new GameObject("another owner");
            _image = new Texture2D(4, 4);
        }

        [TearDown]
        public void TearDown()
        {
            EnvironmentDepthImage.Withdraw(_owner);
            EnvironmentDepthImage.Withdraw(_other);
            if (_owner != null) Object.DestroyImmediate(_owner);
            if (_other != null) Object.DestroyImmediate(_other);
            Object.DestroyImmediate(_image);
        }

        [Test]
        public void PublishingSetsTheGlobalsAndWithdrawingClearsThem()
        {
            var display = Matrix4x4.identity;
            display.m10 = -1f;   // u' = u - v
            Assert.That(EnvironmentDepthImage.Publish(_owner, _image, display, 2f), Is.True);
            Assert.That(EnvironmentDepthImage.current, Is.SameAs(_image));
            Assert.That(Shader.GetGlobalTexture(ShaderIDs.EnvironmentDepthTex), Is.SameAs(_image));
            Assert.That(Shader.GetGlobalVector(ShaderIDs.EnvironmentDepthU), Is.EqualTo(new Vector4(1f, -1f, 0f, 0f)));
            Assert.That(Shader.GetGlobalVector(ShaderIDs.EnvironmentDepthV), Is.EqualTo(new Vector4(0f, 1f, 0f, 0f)));
            Assert.That(Shader.GetGlobalVector(ShaderIDs.EnvironmentDepthParams), Is.EqualTo(new Vector4(1f, 2f, 0f, 0f)));

            EnvironmentDepthImage.Withdraw(_other);
            Assert.That(EnvironmentDepthImage.isAvailable, Is.True, "only the owner withdraws");
            EnvironmentDepthImage.Withdraw(_owner);
            Assert.That(EnvironmentDepthImage.isAvailable, Is.False);
            Assert.That(Shader.GetGlobalTexture(ShaderIDs.EnvironmentDepthTex), Is.SameAs(Texture2D.blackTexture));
            Assert.That(Shader.GetGlobalVector(ShaderIDs.EnvironmentDepthParams), Is.EqualTo(Vector4.zero));
        }

        [Test]
        public void ADestroyedOwnerNoLongerCounts()
        {
            EnvironmentDepthImage.Publish(_owner, _image, Matrix4x4.identity, 1f);
            Object.DestroyImmediate(_owner);
            Assert.That(EnvironmentDepthImage.isAvailable, Is.False);
            Assert.That(EnvironmentDepthImage.current, Is.Null);
        }

        [Test]
        public void NoImageOrADegenerateDisplayTransformPublishesNothing()
        {
            Assert.That(EnvironmentDepthImage.Publish(_owner, null, Matrix4x4.identity, 1f), Is.False);
            Assert.That(EnvironmentDepthImage.Publish(_owner, _image, Matrix4x4.zero, 1f), Is.False);
            Assert.That(EnvironmentDepthImage.isAvailable, Is.False);
            Assert.That(Shader.GetGlobalVector(ShaderIDs.EnvironmentDepthParams).x, Is.EqualTo(0f));
        }

        [Test]
        public void TheDepthScaleIsTheForwardScaleWherePositive()
        {
            Assert.That(EnvironmentDepthImage.ForwardScale(Matrix4x4.Scale(new Vector3(3f, 3f, 3f))), Is.EqualTo(3f).Within(1e-6f));
            Assert.That(EnvironmentDepthImage.DepthScale(3f), Is.EqualTo(3f));
            Assert.That(EnvironmentDepthImage.DepthScale(0f), Is.EqualTo(1f));
            Assert.That(EnvironmentDepthImage.DepthScale(float.NaN), Is.EqualTo(1f));
        }
    }
}
