"""Motion capture: pure codecs plus asyncio receivers behind :class:`~.base.MocapSource`."""
