// The dimension of each of the eight UV channels, as a blittable value.
using System;

namespace RealtimeDestruction.Core
{
    /// <summary>Components per UV channel (0 = channel absent, else 2 to 4), for <see cref="VertexLayout.Create(bool, bool, bool, UvDimensions)"/>.</summary>
    [Serializable]
    public unsafe struct UvDimensions
    {
        fixed int m_Dimension[VertexLayout.MaxUvChannels];

        public int this[int channel]
        {
            get
            {
                if ((uint)channel >= VertexLayout.MaxUvChannels) throw new ArgumentOutOfRangeException(nameof(channel));
                return m_Dimension[channel];
            }
            set
            {
                if ((uint)channel >= VertexLayout.MaxUvChannels) throw new ArgumentOutOfRangeException(nameof(channel));
                m_Dimension[channel] = value;
            }
        }
    }
}
