using UnityEngine;
using UnityEngine.Experimental.Rendering;

namespace SailingPlus.ARWater
{
    // One reflection texture per source camera (the Game view and the Scene view differ in size and would
    // otherwise recreate a shared texture every frame). A few slots, reused least-recently-used.
    sealed class ReflectionTexturePool
    {
        const int k_Slots = 4;
        const int k_DepthBits = 16;
        readonly int[] _ids = new int[k_Slots];
        readonly int[] _lastUsed = new int[k_Slots];
        readonly RenderTexture[] _textures = new RenderTexture[k_Slots];
        readonly Camera[] _cameras = new Camera[k_Slots];

        public RenderTexture Acquire(Camera camera, Vector2Int size, GraphicsFormat format, int frame)
        {
            // A source camera destroyed since (a closed Scene view, a removed camera) gives its texture back now.
            for (int i = 0; i < k_Slots; i++)
                if (_textures[i] != null && _cameras[i] == null) Release(i);
            int id = camera.GetInstanceID();
            int slot = ReflectionTextureRules.ChooseSlot(_ids, _lastUsed, id);
            RenderTexture texture = _textures[slot];
            if (texture == null || texture.width != size.x || texture.height != size.y || texture.graphicsFormat != format)
            {
                Release(slot);
                texture = new RenderTexture(size.x, size.y, k_DepthBits, format)
                {
                    name = "Sailing+ AR Water Reflection",
                    hideFlags = HideFlags.HideAndDontSave,
                    // The water's lookup at the texture's edge must not wrap to the other side.
                    wrapMode = TextureWrapMode.Clamp,
                };
                texture.Create();
                _textures[slot] = texture;
            }
            _ids[slot] = id;
            _cameras[slot] = camera;
            _lastUsed[slot] = frame;
            return texture;
        }

        // The size of the texture held for a camera (zero when none).
        public Vector2Int SizeFor(Camera camera)
        {
            int id = camera.GetInstanceID();
            for (int i = 0; i < k_Slots; i++)
                if (_ids[i] == id && _textures[i] != null) return new Vector2Int(_textures[i].width, _textures[i].height);
            return Vector2Int.zero;
        }

        public void ReleaseAll()
        {
            for (int i = 0; i < k_Slots; i++) Release(i);
        }

        void Release(int slot)
        {
            RenderTexture texture = _textures[slot];
            _textures[slot] = null;
            _ids[slot] = 0;
            _cameras[slot] = null;
            _lastUsed[slot] = 0;
            if (texture == null) return;
            texture.Release();
            ObjectUtility.Destroy(texture);
        }
    }
}
