using System;
using System.Globalization;

namespace UnityEngine
{
    // Behaves as UnityEngine.RectInt (UnityCsReference 6000.0, Runtime/Export/Geometry/RectInt.cs): the members the
    // package uses. xMax = x + width; setting xMin keeps xMax, as Unity's setter does.
    public struct RectInt : IEquatable<RectInt>, IFormattable
    {
        int m_XMin, m_YMin, m_Width, m_Height;

        public RectInt(int xMin, int yMin, int width, int height)
        {
            m_XMin = xMin;
            m_YMin = yMin;
            m_Width = width;
            m_Height = height;
        }

        public RectInt(Vector2Int position, Vector2Int size) : this(position.x, position.y, size.x, size.y) { }

        public static RectInt zero => new RectInt(0, 0, 0, 0);

        public int x { get => m_XMin; set => m_XMin = value; }
        public int y { get => m_YMin; set => m_YMin = value; }
        public int width { get => m_Width; set => m_Width = value; }
        public int height { get => m_Height; set => m_Height = value; }

        public int xMin
        {
            get => Math.Min(m_XMin, m_XMin + m_Width);
            set
            {
                int oldXMax = xMax;
                m_XMin = value;
                m_Width = oldXMax - m_XMin;
            }
        }

        public int yMin
        {
            get => Math.Min(m_YMin, m_YMin + m_Height);
            set
            {
                int oldYMax = yMax;
                m_YMin = value;
                m_Height = oldYMax - m_YMin;
            }
        }

        public int xMax { get => Math.Max(m_XMin, m_XMin + m_Width); set => m_Width = value - m_XMin; }
        public int yMax { get => Math.Max(m_YMin, m_YMin + m_Height); set => m_Height = value - m_YMin; }

        public Vector2 center => new Vector2(x + m_Width / 2f, y + m_Height / 2f);
        public Vector2Int position { get => new Vector2Int(m_XMin, m_YMin); set { m_XMin = value.x; m_YMin = value.y; } }
        public Vector2Int size { get => new Vector2Int(m_Width, m_Height); set { m_Width = value.x; m_Height = value.y; } }

        public bool Contains(Vector2Int position)
            => position.x >= xMin && position.y >= yMin && position.x < xMax && position.y < yMax;

        public bool Overlaps(RectInt other)
            => other.xMin < xMax && other.xMax > xMin && other.yMin < yMax && other.yMax > yMin;

        public static bool operator ==(RectInt lhs, RectInt rhs) => lhs.Equals(rhs);
        public static bool operator !=(RectInt lhs, RectInt rhs) => !lhs.Equals(rhs);

        public bool Equals(RectInt other)
            => m_XMin == other.m_XMin && m_YMin == other.m_YMin && m_Width == other.m_Width && m_Height == other.m_Height;

        public override bool Equals(object other) => other is RectInt r && Equals(r);

        public override int GetHashCode() => HashCode.Combine(m_XMin, m_YMin, m_Width, m_Height);

        public override string ToString() => ToString(null, null);
        public string ToString(string format) => ToString(format, null);

        public string ToString(string format, IFormatProvider formatProvider)
        {
            formatProvider ??= CultureInfo.InvariantCulture.NumberFormat;
            return string.Format("(x:{0}, y:{1}, width:{2}, height:{3})", x.ToString(format, formatProvider),
                y.ToString(format, formatProvider), width.ToString(format, formatProvider), height.ToString(format, formatProvider));
        }
    }
}
